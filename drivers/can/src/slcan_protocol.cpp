#include "drivers/can/slcan_protocol.hpp"

#include <array>

namespace ravon::drivers::can::slcan {
namespace {

constexpr std::array<std::uint8_t, 16> kFdLengths = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
constexpr std::array<std::uint32_t, 9> kBitrates = {10'000,  20'000,  50'000,  100'000,  125'000,
                                                    250'000, 500'000, 800'000, 1'000'000};
constexpr char kHexDigits[] = "0123456789ABCDEF";

std::optional<std::uint32_t> parse_hex(std::string_view digits) {
  std::uint32_t value = 0;
  for (const char digit : digits) {
    std::uint32_t nibble = 0;
    if (digit >= '0' && digit <= '9') {
      nibble = static_cast<std::uint32_t>(digit - '0');
    } else if (digit >= 'A' && digit <= 'F') {
      nibble = static_cast<std::uint32_t>(digit - 'A' + 10);
    } else if (digit >= 'a' && digit <= 'f') {
      nibble = static_cast<std::uint32_t>(digit - 'a' + 10);
    } else {
      return std::nullopt;
    }
    value = (value << 4) | nibble;
  }
  return value;
}

void append_hex(std::string& out, std::uint32_t value, int digits) {
  for (int shift = 4 * (digits - 1); shift >= 0; shift -= 4)
    out.push_back(kHexDigits[(value >> shift) & 0xF]);
}

tl::unexpected<std::string> malformed(std::string_view line, const std::string& why) {
  return tl::unexpected("malformed SLCAN line \"" + std::string(line.substr(0, 40)) + "\": " + why);
}

}  // namespace

std::optional<std::uint8_t> fd_dlc_code(std::uint8_t length) {
  for (std::size_t code = 0; code < kFdLengths.size(); ++code) {
    if (kFdLengths[code] == length) return static_cast<std::uint8_t>(code);
  }
  return std::nullopt;
}

std::uint8_t fd_length(std::uint8_t dlc_code) {
  return kFdLengths[dlc_code & 0xF];
}

tl::expected<ReceivedFrame, std::string> parse_frame(std::string_view line) {
  if (line.empty()) return malformed(line, "empty line");
  ReceivedFrame received;
  auto& frame = received.frame;
  const char kind = line.front();
  switch (kind) {
    case 't':
      break;
    case 'T':
      frame.extended = true;
      break;
    case 'r':
      frame.remote = true;
      break;
    case 'R':
      frame.remote = frame.extended = true;
      break;
    case 'd':
    case 'b':
      frame.fd = true;
      break;
    case 'D':
    case 'B':
      frame.fd = frame.extended = true;
      break;
    default:
      return malformed(line, std::string("unknown frame type '") + kind + "'");
  }
  const std::size_t id_digits = frame.extended ? 8 : 3;
  if (line.size() < 1 + id_digits + 1) return malformed(line, "too short for an identifier and a DLC");
  const auto id = parse_hex(line.substr(1, id_digits));
  if (!id) return malformed(line, "identifier is not hexadecimal");
  if (*id > (frame.extended ? 0x1FFFFFFFU : 0x7FFU)) return malformed(line, "identifier out of range");
  frame.id = *id;

  const auto dlc = parse_hex(line.substr(1 + id_digits, 1));
  if (!dlc) return malformed(line, "DLC is not a hexadecimal digit");
  if (frame.fd) {
    frame.length = fd_length(static_cast<std::uint8_t>(*dlc));
  } else {
    if (*dlc > 8) return malformed(line, "DLC above 8 on a classic frame");
    frame.length = static_cast<std::uint8_t>(*dlc);
  }

  std::size_t position = 2 + id_digits;
  const std::size_t data_digits = frame.remote ? 0 : 2U * frame.length;
  if (line.size() < position + data_digits) return malformed(line, "fewer data bytes than the DLC says");
  for (std::size_t byte = 0; byte < frame.length && !frame.remote; ++byte) {
    const auto value = parse_hex(line.substr(position + 2 * byte, 2));
    if (!value) return malformed(line, "data byte is not hexadecimal");
    frame.data[byte] = static_cast<std::uint8_t>(*value);
  }
  position += data_digits;

  const std::size_t rest = line.size() - position;
  if (rest == 4) {
    const auto stamp = parse_hex(line.substr(position, 4));
    if (!stamp) return malformed(line, "time stamp is not hexadecimal");
    if (*stamp >= kTimestampModulus) return malformed(line, "time stamp above 59999 ms");
    received.timestamp_ms = static_cast<std::uint16_t>(*stamp);
  } else if (rest != 0) {
    return malformed(line, std::to_string(rest) + " trailing characters (a time stamp is 4)");
  }
  return received;
}

tl::expected<std::string, std::string> format_frame(const hal::CanFrame& frame) {
  if (frame.id > (frame.extended ? 0x1FFFFFFFU : 0x7FFU))
    return tl::unexpected(std::string("identifier out of range"));
  std::string line;
  std::uint32_t dlc = frame.length;
  if (frame.fd) {
    if (frame.remote) return tl::unexpected(std::string("CAN FD has no remote frames"));
    const auto code = fd_dlc_code(frame.length);
    if (!code) return tl::unexpected("no CAN FD DLC for " + std::to_string(frame.length) + " bytes");
    dlc = *code;
    line.push_back(frame.extended ? 'D' : 'd');
  } else {
    if (frame.length > hal::CanFrame::kMaxClassicData) {
      return tl::unexpected("classic frame of " + std::to_string(frame.length) + " bytes");
    }
    line.push_back(frame.remote ? (frame.extended ? 'R' : 'r') : (frame.extended ? 'T' : 't'));
  }
  append_hex(line, frame.id, frame.extended ? 8 : 3);
  append_hex(line, dlc, 1);
  if (!frame.remote) {
    for (std::size_t byte = 0; byte < frame.length; ++byte) append_hex(line, frame.data[byte], 2);
  }
  line.push_back(kAck);
  return line;
}

std::optional<std::string> bitrate_command(std::uint32_t bits_per_second) {
  for (std::size_t index = 0; index < kBitrates.size(); ++index) {
    if (kBitrates[index] == bits_per_second) return "S" + std::to_string(index);
  }
  return std::nullopt;
}

void LineSplitter::append(std::string_view bytes) {
  if (consumed_ > 0) {
    buffer_.erase(0, consumed_);
    consumed_ = 0;
  }
  buffer_.append(bytes);
}

std::optional<LineSplitter::Item> LineSplitter::next() {
  while (consumed_ < buffer_.size()) {
    const char byte = buffer_[consumed_++];
    if (byte == kNack) {
      line_.clear();
      discarding_ = false;
      return Item{Kind::kRefusal, {}};
    }
    if (byte == kAck) {
      if (discarding_) {
        discarding_ = false;
        line_.clear();
        continue;
      }
      std::swap(last_line_, line_);
      line_.clear();
      return Item{Kind::kLine, last_line_};
    }
    if (discarding_) continue;
    if (byte == '\n') continue;  // some adapters end lines with "\r\n"
    line_.push_back(byte);
    if (line_.size() > kMaxLineLength) {
      discarding_ = true;
      line_.clear();
      return Item{Kind::kOverlong, {}};
    }
  }
  return std::nullopt;
}

}  // namespace ravon::drivers::can::slcan
