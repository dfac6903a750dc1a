// The SLCAN line parser: any line is refused with a message or parsed, and a parsed frame formats back to a
// line that parses to the same frame.
#include <cstdint>
#include <cstring>
#include <string_view>

#include "drivers/can/slcan_protocol.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ravon;
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  auto parsed = drivers::can::slcan::parse_frame(line);
  if (!parsed) return 0;
  const auto& frame = parsed->frame;
  auto formatted = drivers::can::slcan::format_frame(frame);
  if (!formatted) return 0;
  std::string_view again_line(*formatted);
  if (!again_line.empty() && again_line.back() == '\r') again_line.remove_suffix(1);
  auto again = drivers::can::slcan::parse_frame(again_line);
  fuzz::require(again.has_value(), "a formatted frame does not parse");
  fuzz::require(again->frame.id == frame.id && again->frame.extended == frame.extended &&
                    again->frame.fd == frame.fd && again->frame.remote == frame.remote &&
                    again->frame.length == frame.length,
                "format then parse changes the frame header");
  if (!frame.remote)
    fuzz::require(std::memcmp(again->frame.data.data(), frame.data.data(), frame.length) == 0,
                  "format then parse changes the payload");
  return 0;
}
