#pragma once
// The bus the unit is on: a rig file's can section (slcan or socketcan), or an SLCAN adapter's tty or a
// SocketCAN interface named on the command line. SocketCAN receives only the unit's sample identifiers.
#include <memory>
#include <string>

#include "hal/can_bus.hpp"
#include "hal/result.hpp"

namespace ravon::apps::ptu {

struct BusOptions {
  std::string rig;                  // a rig file
  std::string backend;              // "slcan" or "socketcan"; empty: the one --device or --interface implies
  std::string device;               // an SLCAN adapter's tty
  std::string interface;            // a SocketCAN interface
  std::uint32_t bitrate = 500'000;  // SLCAN
};

struct OpenedBus {
  std::unique_ptr<hal::CanBus> bus;  // not started
  std::string name;                  // the interface or the tty, for messages
};

// kConfig for options that name no bus, two buses, or a rig whose CAN backend is not a live one.
hal::Result<OpenedBus> open_bus(const BusOptions& options);

}  // namespace ravon::apps::ptu
