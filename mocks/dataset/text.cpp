#include "mocks/dataset/text.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "read_whole_file.hpp"

namespace ravon::mocks::dataset {
namespace {

constexpr std::string_view kBlanks = " \t\r";

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(kBlanks);
  return text.substr(first, last - first + 1);
}

template <typename Integer>
hal::Result<Integer> parse_integer(std::string_view field, const TextLocation& where, std::string_view what,
                                   int base) {
  Integer value{};
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value, base);
  if (field.empty()) return tl::unexpected(text_error(where, std::string(what) + ": empty field"));
  if (ec == std::errc::result_out_of_range) {
    return tl::unexpected(
        text_error(where, std::string(what) + ": " + quote_field(field) + " is out of range"));
  }
  if (ec != std::errc() || ptr != end) {
    return tl::unexpected(
        text_error(where, std::string(what) + ": " + quote_field(field) + " is not an integer"));
  }
  return value;
}

}  // namespace

hal::Error text_error(const TextLocation& where, std::string_view what) {
  std::string message(where.file);
  if (where.line > 0) message += ":" + std::to_string(where.line);
  message += ": ";
  message += what;
  return hal::Error{hal::ErrorCode::kInvalidData, std::move(message)};
}

std::string quote_field(std::string_view field) {
  constexpr std::size_t kMaxShown = 40;
  std::string text = "'";
  text += field.substr(0, kMaxShown);
  if (field.size() > kMaxShown) text += "...";
  text += "'";
  return text;
}

hal::Status check_yaml_shape(std::string_view text, std::string_view file_name) {
  constexpr std::size_t kMaxBytes = 1 << 20;
  constexpr int kMaxDepth = 32;
  constexpr std::size_t kMaxIndent = 128;
  if (text.size() > kMaxBytes) {
    return tl::unexpected(text_error({file_name, 0}, "larger than 1 MiB; not a calibration file"));
  }
  int depth = 0;
  std::size_t line = 1;
  std::size_t indent = 0;
  bool at_line_start = true;
  for (char c : text) {
    if (c == '\n') {
      ++line;
      indent = 0;
      at_line_start = true;
      continue;
    }
    if (at_line_start && c == ' ') {
      if (++indent > kMaxIndent) {
        return tl::unexpected(
            text_error({file_name, line}, "indented deeper than 128 columns; refusing to parse"));
      }
      continue;
    }
    at_line_start = false;
    if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) {
        return tl::unexpected(
            text_error({file_name, line}, "nested deeper than 32 levels; refusing to parse"));
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return {};
}

hal::Result<std::string> read_text_file(const std::filesystem::path& path) {
  std::string text;
  if (auto status = read_whole_file(path, text, ""); !status) return tl::unexpected(status.error());
  return text;
}

std::vector<NumberedLine> content_lines(std::string_view text, CommentLines comments) {
  std::vector<NumberedLine> lines;
  std::size_t number = 0;
  while (!text.empty()) {
    ++number;
    const auto end = text.find('\n');
    const std::string_view raw = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    if (comments == CommentLines::kSkipHash && line.front() == '#') continue;
    lines.push_back({number, line});
  }
  return lines;
}

std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> fields;
  while (true) {
    const auto comma = line.find(',');
    fields.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    line.remove_prefix(comma + 1);
  }
  return fields;
}

std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> fields;
  constexpr std::string_view kSeparators = " \t\r";
  std::size_t start = line.find_first_not_of(kSeparators);
  while (start != std::string_view::npos) {
    const std::size_t end = line.find_first_of(kSeparators, start);
    fields.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    start = end == std::string_view::npos ? end : line.find_first_not_of(kSeparators, end);
  }
  return fields;
}

hal::Result<double> parse_finite_double(std::string_view field, const TextLocation& where,
                                        std::string_view what) {
  if (field.empty()) return tl::unexpected(text_error(where, std::string(what) + ": empty field"));
  double value = 0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ec == std::errc::result_out_of_range) {
    return tl::unexpected(
        text_error(where, std::string(what) + ": " + quote_field(field) + " is out of range"));
  }
  if (ec != std::errc() || ptr != end) {
    return tl::unexpected(
        text_error(where, std::string(what) + ": " + quote_field(field) + " is not a number"));
  }
  if (!std::isfinite(value)) {
    return tl::unexpected(text_error(
        where, std::string(what) + ": " + quote_field(field) + " is not finite (NaN or infinity)"));
  }
  return value;
}

hal::Result<std::int64_t> parse_int64(std::string_view field, const TextLocation& where,
                                      std::string_view what) {
  return parse_integer<std::int64_t>(field, where, what, 10);
}

hal::Result<std::uint64_t> parse_uint64(std::string_view field, const TextLocation& where,
                                        std::string_view what) {
  return parse_integer<std::uint64_t>(field, where, what, 10);
}

hal::Result<std::uint64_t> parse_hex_uint64(std::string_view field, const TextLocation& where,
                                            std::string_view what) {
  if (field.starts_with("0x") || field.starts_with("0X")) field.remove_prefix(2);
  return parse_integer<std::uint64_t>(field, where, what, 16);
}

hal::Result<std::int64_t> parse_seconds_as_ns(std::string_view field, const TextLocation& where,
                                              std::string_view what) {
  constexpr std::int64_t kNsPerSecond = 1'000'000'000;
  if (field.find_first_of("eE") != std::string_view::npos) {
    auto seconds = parse_finite_double(field, where, what);
    if (!seconds) return tl::unexpected(seconds.error());
    const double ns = *seconds * 1e9;
    if (std::fabs(ns) >= 9.2e18) {
      return tl::unexpected(
          text_error(where, std::string(what) + ": " + quote_field(field) + " is out of range"));
    }
    return static_cast<std::int64_t>(std::llround(ns));
  }
  const bool negative = field.starts_with('-');
  const std::string_view magnitude = negative ? field.substr(1) : field;
  const auto dot = magnitude.find('.');
  const std::string_view whole = magnitude.substr(0, dot);
  std::string_view fraction = dot == std::string_view::npos ? std::string_view{} : magnitude.substr(dot + 1);
  if (whole.empty() && fraction.empty()) {
    return tl::unexpected(
        text_error(where, std::string(what) + ": " + quote_field(field) + " is not a number"));
  }
  const auto not_digits = [](std::string_view digits) {
    return digits.find_first_not_of("0123456789") != std::string_view::npos;
  };
  if (not_digits(whole) || not_digits(fraction) || magnitude.starts_with('+')) {
    return tl::unexpected(
        text_error(where, std::string(what) + ": " + quote_field(field) + " is not a number"));
  }
  std::int64_t seconds = 0;
  if (!whole.empty()) {
    auto parsed = parse_integer<std::int64_t>(whole, where, what, 10);
    if (!parsed) return tl::unexpected(parsed.error());
    seconds = *parsed;
  }
  std::int64_t fraction_ns = 0;
  std::int64_t scale = kNsPerSecond;
  for (std::size_t i = 0; i < fraction.size() && i < 9; ++i) {
    scale /= 10;
    fraction_ns += (fraction[i] - '0') * scale;
  }
  if (fraction.size() > 9 && fraction[9] >= '5') ++fraction_ns;  // round to the nearest nanosecond
  std::int64_t ns = 0;
  if (__builtin_mul_overflow(seconds, kNsPerSecond, &ns) || __builtin_add_overflow(ns, fraction_ns, &ns)) {
    return tl::unexpected(
        text_error(where, std::string(what) + ": " + quote_field(field) + " is out of range"));
  }
  return negative ? -ns : ns;
}

}  // namespace ravon::mocks::dataset
