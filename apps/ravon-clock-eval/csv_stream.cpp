#include "csv_stream.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <fstream>
#include <string_view>
#include <utility>

namespace ravon::clock_eval {
namespace {

std::string_view trimmed(std::string_view field) {
  while (!field.empty() && (field.back() == ' ' || field.back() == '\r')) field.remove_suffix(1);
  while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
  return field;
}

// Splits off the next comma-separated field; false when the line has too few or too many fields.
bool next_field(std::string_view& rest, std::string_view& field, bool last) {
  const std::size_t comma = rest.find(',');
  if (last != (comma == std::string_view::npos)) return false;
  field = trimmed(rest.substr(0, comma));
  rest = last ? std::string_view() : rest.substr(comma + 1);
  return true;
}

template <typename T>
bool parse_field(std::string_view& rest, T& value, bool last) {
  std::string_view field;
  if (!next_field(rest, field, last)) return false;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  return error == std::errc() && end == field.data() + field.size();
}

bool is_header(std::string_view line) {
  const std::string_view start = trimmed(line);
  return !start.empty() && std::isalpha(static_cast<unsigned char>(start.front()));
}

bool is_known_header(std::string_view rest) {
  std::array<std::string_view, 3> names;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!next_field(rest, names[i], i + 1 == names.size())) return false;
  return (names[0] == "device_ns" || names[0] == "device_ticks") && names[1] == "host_ns" &&
         names[2] == "true_ns";
}

std::string where(const std::string& path, std::size_t line) {
  return path + ":" + std::to_string(line) + ": ";
}

}  // namespace

hal::Result<ClockStream> read_csv_stream(const std::string& path, const CsvClock& clock) {
  std::ifstream in(path);
  if (!in) return hal::make_error(hal::ErrorCode::kIo, path + ": cannot open for reading");
  const std::uint64_t max_ticks = clock.counter_bits >= 64 ? ~0ULL : (1ULL << clock.counter_bits) - 1;
  ClockStream stream;
  stream.name = path;
  std::string line;
  bool first = true;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r" || line.front() == '#') continue;
    if (std::exchange(first, false) && is_header(line)) {
      if (is_known_header(line)) continue;
      return hal::make_error(hal::ErrorCode::kInvalidData,
                             where(path, number) + "header `" + line +
                                 "` names other columns than `device_ns,host_ns,true_ns` (or "
                                 "`device_ticks,host_ns,true_ns`)");
    }
    std::string_view rest(line);
    std::uint64_t ticks = 0;
    ClockSample sample;
    if (!parse_field(rest, ticks, false) || !parse_field(rest, sample.arrival.ns, false) ||
        !parse_field(rest, sample.true_ns, true)) {
      return hal::make_error(
          hal::ErrorCode::kInvalidData,
          where(path, number) + "expected `device_ns,host_ns,true_ns` (integers), got `" + line + "`");
    }
    if (ticks > max_ticks) {
      return hal::make_error(hal::ErrorCode::kInvalidData,
                             where(path, number) + "device stamp " + std::to_string(ticks) +
                                 " does not fit the declared " + std::to_string(clock.counter_bits) +
                                 "-bit counter");
    }
    sample.device = hal::DeviceTime{ticks, clock.ticks_per_second, clock.counter_bits};
    stream.samples.push_back(sample);
  }
  if (stream.samples.empty()) return hal::make_error(hal::ErrorCode::kInvalidData, path + ": no samples");
  return stream;
}

hal::Status write_csv_stream(const ClockStream& stream, const std::string& path) {
  std::ofstream out(path);
  if (!out) return hal::make_error(hal::ErrorCode::kIo, path + ": cannot open for writing");
  if (stream.samples.empty())
    return hal::make_error(hal::ErrorCode::kInvalidData, path + ": no samples to write");
  const hal::DeviceTime& clock = stream.samples.front().device;
  const bool ns64 = clock.ticks_per_second == 1'000'000'000 && clock.counter_bits == 64;
  out << "# " << stream.name;
  if (!ns64) {
    out << ": score with --ticks-per-second " << clock.ticks_per_second << " --counter-bits "
        << static_cast<unsigned>(clock.counter_bits);
  }
  out << '\n' << (ns64 ? "device_ns" : "device_ticks") << ",host_ns,true_ns\n";
  for (const ClockSample& s : stream.samples) {
    if (s.device.ticks_per_second != clock.ticks_per_second || s.device.counter_bits != clock.counter_bits) {
      return hal::make_error(hal::ErrorCode::kInvalidData,
                             path + ": the CSV format holds the stamps of one device clock only");
    }
    out << s.device.ticks << ',' << s.arrival.ns << ',' << s.true_ns << '\n';
  }
  if (!out) return hal::make_error(hal::ErrorCode::kIo, path + ": write failed");
  return {};
}

}  // namespace ravon::clock_eval
