#pragma once
// The keystore's times, whole seconds in UTC: as the permissions document writes them
// ("2026-12-19T12:00:00") and as messages show them ("2026-12-19 12:00:00 UTC").
#include <chrono>
#include <ctime>
#include <optional>
#include <string>
#include <string_view>

namespace ravon::drivers::dds::keystore {

using TimePoint = std::chrono::system_clock::time_point;

std::string xml_time(TimePoint time);
std::string readable_time(TimePoint time);
// "YYYY-MM-DDTHH:MM:SS" with an optional "Z"; nullopt for anything else, or a year outside 1970-2199
// (beyond which system_clock's nanoseconds run out).
std::optional<TimePoint> parse_xml_time(std::string_view text);
// A broken-down UTC time (ASN1_TIME_to_tm's) as a time point.
TimePoint from_utc_tm(const std::tm& tm);

}  // namespace ravon::drivers::dds::keystore
