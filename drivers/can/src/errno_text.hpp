#pragma once
// "what: <strerror(errno)>", for the adapters' system-call errors.
#include <cerrno>
#include <cstring>
#include <string>

namespace ravon::drivers::can {

inline std::string errno_text(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

}  // namespace ravon::drivers::can
