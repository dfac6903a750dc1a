#pragma once
// SLCAN (Lawicel) ASCII lines, as USB-CAN adapters speak them over a serial port. Pure functions over
// strings: no I/O here. A line is everything before its terminating '\r'.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <tl/expected.hpp>

#include "hal/can.hpp"

namespace ravon::drivers::can::slcan {

inline constexpr char kAck = '\r';
inline constexpr char kNack = '\a';
inline constexpr std::size_t kMaxLineLength = 160;  // 'D' + 8 id + 1 dlc + 128 data + 4 stamp, with room
inline constexpr std::uint32_t kTimestampModulus = 60'000;  // adapter stamps are milliseconds modulo 60 s

struct ReceivedFrame {
  hal::CanFrame frame;
  std::optional<std::uint16_t> timestamp_ms;  // the adapter's stamp, when time stamps are on (Z1)
};

// A frame line: t/T (data, standard/extended), r/R (remote), d/D (FD), b/B (FD with bit-rate switch),
// then the id, one DLC digit, the data and, optionally, 4 hex digits of adapter time. The error
// names what is wrong with the line.
tl::expected<ReceivedFrame, std::string> parse_frame(std::string_view line);

// The line that sends `frame`, with its '\r'; refused when the frame cannot be sent as SLCAN.
tl::expected<std::string, std::string> format_frame(const hal::CanFrame& frame);

// "S0".."S8" for the standard bit rates (10k .. 1M); nothing for a rate SLCAN cannot set.
std::optional<std::string> bitrate_command(std::uint32_t bits_per_second);

// Lines for an FD frame's length: the DLC code (0..15) and back.
std::optional<std::uint8_t> fd_dlc_code(std::uint8_t length);
std::uint8_t fd_length(std::uint8_t dlc_code);

// Splits a byte stream into lines. Bytes after kMaxLineLength without a '\r' make an overlong line,
// which is reported once and dropped up to its end.
class LineSplitter {
 public:
  enum class Kind { kLine, kRefusal, kOverlong };
  struct Item {
    Kind kind;
    std::string_view line;  // valid until the next call
  };

  void append(std::string_view bytes);
  // The next complete item, if there is one.
  std::optional<Item> next();

 private:
  std::string buffer_;
  std::size_t consumed_ = 0;
  std::string line_;
  std::string last_line_;
  bool discarding_ = false;
};

}  // namespace ravon::drivers::can::slcan
