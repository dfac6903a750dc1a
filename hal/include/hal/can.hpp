#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "hal/time.hpp"

namespace ravon::hal {

enum class StampSource { kHardware, kKernel, kUserSpace };

const char* to_string(StampSource source);

struct CanFrame {
  static constexpr std::size_t kMaxClassicData = 8;
  static constexpr std::size_t kMaxFdData = 64;

  std::uint32_t id = 0;  // 11-bit standard or 29-bit extended identifier
  bool extended = false;
  bool fd = false;
  bool remote = false;
  std::uint8_t length = 0;  // payload bytes (for classic CAN this is the DLC)
  std::array<std::uint8_t, kMaxFdData> data{};

  HostTime received;  // receive stamp on the host's system clock
  StampSource stamp_source = StampSource::kUserSpace;
  std::optional<DeviceTime> adapter_time;  // an adapter's own stamp (SLCAN), when it gives one
};

enum class BusState { kErrorActive, kErrorPassive, kBusOff, kDown };

const char* to_string(BusState state);

}  // namespace ravon::hal
