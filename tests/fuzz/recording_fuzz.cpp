// The recording's own CSV readers (camera stamps, wheel samples, CAN frames): any text is refused with a
// message or read, and what was read formats back to rows that read the same.
#include <cstdint>

#include "fuzz_input.hpp"
#include "mocks/recording/recording_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ravon;
  using namespace ravon::mocks::recording;
  const auto input = fuzz::select(data, size);
  switch (input.selector % 3) {
    case 0:
      (void)parse_camera_stamps_csv(input.text, "stamps.csv");
      break;
    case 1: {
      auto samples = parse_wheels_csv(input.text, "wheels0/data.csv");
      if (!samples || samples->empty()) break;
      std::string rows = "#header\n";
      for (const auto& sample : *samples) format_wheel_row(sample, rows);
      auto again = parse_wheels_csv(rows, "again.csv");
      fuzz::require(again && again->size() == samples->size(), "wheel rows do not read back");
      fuzz::require(again->back().ticks == samples->back().ticks, "wheel ticks change on a round trip");
      break;
    }
    default: {
      auto frames = parse_can_csv(input.text, "can0/data.csv");
      if (!frames || frames->empty()) break;
      std::string rows = "#header\n";
      for (const auto& frame : *frames) format_can_row(frame, rows);
      auto again = parse_can_csv(rows, "again.csv");
      fuzz::require(again && again->size() == frames->size(), "CAN rows do not read back");
      fuzz::require(again->back().id == frames->back().id && again->back().data == frames->back().data,
                    "CAN frame changes on a round trip");
      break;
    }
  }
  return 0;
}
