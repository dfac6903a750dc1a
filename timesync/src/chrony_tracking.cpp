#include "timesync/chrony_tracking.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace ravon::timesync {
namespace {

constexpr std::array<const char*, 14> kFieldNames{
    "ref id",      "reference name",  "stratum",         "reference time",     "system offset",
    "last offset", "rms offset",      "frequency",       "residual frequency", "skew",
    "root delay",  "root dispersion", "update interval", "leap status"};

bool parse_double(std::string_view text, double& out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(out);
}

}  // namespace

hal::Result<ChronyTracking> parse_chrony_tracking(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  std::array<std::string_view, kFieldNames.size()> fields;
  std::size_t count = 0;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    if (count == fields.size()) {
      return hal::make_error(hal::ErrorCode::kInvalidData, "chronyc tracking: more than " +
                                                               std::to_string(fields.size()) +
                                                               " fields in `" + std::string(line) + "`");
    }
    fields[count++] =
        line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (count != fields.size()) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           "chronyc tracking: expected " + std::to_string(fields.size()) + " fields, got " +
                               std::to_string(count) + " in `" + std::string(line) + "`");
  }
  auto bad = [&](std::size_t index) {
    return hal::make_error(hal::ErrorCode::kInvalidData, std::string("chronyc tracking: field ") +
                                                             kFieldNames[index] + " `" +
                                                             std::string(fields[index]) + "` does not parse");
  };
  ChronyTracking t;
  {
    const auto [end, error] =
        std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), t.reference_id, 16);
    if (error != std::errc() || end != fields[0].data() + fields[0].size()) return bad(0);
  }
  t.reference_name = std::string(fields[1]);
  {
    const auto [end, error] =
        std::from_chars(fields[2].data(), fields[2].data() + fields[2].size(), t.stratum);
    if (error != std::errc() || end != fields[2].data() + fields[2].size()) return bad(2);
  }
  std::array<double*, 10> numbers{&t.reference_time_s, &t.system_offset_s, &t.last_offset_s,
                                  &t.rms_offset_s,     &t.frequency_ppm,   &t.residual_frequency_ppm,
                                  &t.skew_ppm,         &t.root_delay_s,    &t.root_dispersion_s,
                                  &t.update_interval_s};
  for (std::size_t i = 0; i < numbers.size(); ++i) {
    if (!parse_double(fields[3 + i], *numbers[i])) return bad(3 + i);
  }
  const std::string_view leap = fields[13];
  if (leap == "Normal") {
    t.leap = LeapStatus::kNormal;
  } else if (leap == "Insert second") {
    t.leap = LeapStatus::kInsertSecond;
  } else if (leap == "Delete second") {
    t.leap = LeapStatus::kDeleteSecond;
  } else if (leap == "Not synchronised") {
    t.leap = LeapStatus::kNotSynchronised;
  } else {
    return bad(13);
  }
  return t;
}

}  // namespace ravon::timesync
