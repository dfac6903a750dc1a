#include "csv_stream.hpp"

#include <charconv>
#include <fstream>
#include <string_view>

namespace ravon::clock_eval {
namespace {

template <typename T>
bool parse_field(std::string_view& rest, T& value, bool last) {
  const std::size_t comma = rest.find(',');
  if (last != (comma == std::string_view::npos)) return false;
  std::string_view field = rest.substr(0, comma);
  while (!field.empty() && (field.back() == ' ' || field.back() == '\r')) field.remove_suffix(1);
  while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error != std::errc() || end != field.data() + field.size()) return false;
  rest = last ? std::string_view() : rest.substr(comma + 1);
  return true;
}

}  // namespace

hal::Result<ClockStream> read_csv_stream(const std::string& path) {
  std::ifstream in(path);
  if (!in) return hal::make_error(hal::ErrorCode::kIo, path + ": cannot open for reading");
  ClockStream stream;
  stream.name = path;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r" || line.front() == '#') continue;
    std::string_view rest(line);
    std::uint64_t device_ns = 0;
    ClockSample sample;
    if (!parse_field(rest, device_ns, false) || !parse_field(rest, sample.arrival.ns, false) ||
        !parse_field(rest, sample.true_ns, true)) {
      return hal::make_error(hal::ErrorCode::kInvalidData,
                             path + ":" + std::to_string(number) +
                                 ": expected `device_ns,host_ns,true_ns` (integers), got `" + line + "`");
    }
    sample.device = hal::DeviceTime{device_ns, 1'000'000'000, 64};
    stream.samples.push_back(sample);
  }
  if (stream.samples.empty()) return hal::make_error(hal::ErrorCode::kInvalidData, path + ": no samples");
  return stream;
}

hal::Status write_csv_stream(const ClockStream& stream, const std::string& path) {
  std::ofstream out(path);
  if (!out) return hal::make_error(hal::ErrorCode::kIo, path + ": cannot open for writing");
  out << "# device_ns,host_ns,true_ns (" << stream.name << ")\n";
  for (const ClockSample& s : stream.samples) {
    if (s.device.ticks_per_second != 1'000'000'000 || s.device.counter_bits != 64) {
      return hal::make_error(hal::ErrorCode::kInvalidData,
                             path + ": the CSV format holds 64-bit nanosecond device stamps only");
    }
    out << s.device.ticks << ',' << s.arrival.ns << ',' << s.true_ns << '\n';
  }
  if (!out) return hal::make_error(hal::ErrorCode::kIo, path + ": write failed");
  return {};
}

}  // namespace ravon::clock_eval
