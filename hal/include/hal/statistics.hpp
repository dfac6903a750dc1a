#pragma once
#include <cstdint>

namespace ravon::hal {

struct CameraStatistics {
  std::uint64_t frames = 0;  // delivered stereo pairs
  std::uint64_t drops = 0;   // frames seen but not delivered (unpaired, incomplete, late)
  std::uint64_t errors = 0;  // transport or device errors
};

struct CanStatistics {
  std::uint64_t frames = 0;  // frames received
  std::uint64_t drops = 0;   // frames lost before we saw them (socket overflow, adapter overrun)
  std::uint64_t errors = 0;  // error frames and malformed input
};

}  // namespace ravon::hal
