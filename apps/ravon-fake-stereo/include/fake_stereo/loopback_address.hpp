#pragma once
// Fake GigE cameras need one address each, and Aravis's fake camera listens only on an address that an
// interface carries. Linux routes all of 127.0.0.0/8 to lo, but only 127.0.0.1 is on it by default: a
// second camera on 127.0.0.2 needs `ip addr add 127.0.0.2/8 dev lo` (root). This does that when it can.
#include <string>

#include "hal/result.hpp"

namespace ravon::fake_stereo {

bool address_on_an_interface(const std::string& address);

// Succeeds when `address` is on an interface, adding a 127.x.y.z address to lo first when it is missing
// and this process is root. Otherwise the error says what to run.
hal::Status ensure_local_address(const std::string& address);

}  // namespace ravon::fake_stereo
