#include "time_format.hpp"

#include <cstdio>

namespace ravon::drivers::dds::keystore {

namespace {

struct Civil {
  int year;
  unsigned month, day;
  long hours, minutes, seconds;
};

Civil civil(TimePoint time) {
  const auto seconds = std::chrono::floor<std::chrono::seconds>(time);
  const auto days = std::chrono::floor<std::chrono::days>(seconds);
  const std::chrono::year_month_day date(days);
  const std::chrono::hh_mm_ss clock(seconds - days);
  return {static_cast<int>(date.year()),
          static_cast<unsigned>(date.month()),
          static_cast<unsigned>(date.day()),
          static_cast<long>(clock.hours().count()),
          static_cast<long>(clock.minutes().count()),
          static_cast<long>(clock.seconds().count())};
}

TimePoint from_civil(int year, unsigned month, unsigned day, int hours, int minutes, int seconds) {
  const std::chrono::sys_days days{std::chrono::year{year} / std::chrono::month{month} /
                                   std::chrono::day{day}};
  return TimePoint(days + std::chrono::hours{hours} + std::chrono::minutes{minutes} +
                   std::chrono::seconds{seconds});
}

// `separator` between date and time, `suffix` after it.
std::string format(TimePoint time, char separator, const char* suffix) {
  const Civil c = civil(time);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02u-%02u%c%02ld:%02ld:%02ld%s", c.year, c.month, c.day, separator,
                c.hours, c.minutes, c.seconds, suffix);
  return text;
}

bool digits(std::string_view text, std::size_t at, std::size_t count, int& value) {
  value = 0;
  for (std::size_t i = at; i < at + count; ++i) {
    if (text[i] < '0' || text[i] > '9') return false;
    value = value * 10 + (text[i] - '0');
  }
  return true;
}

}  // namespace

std::string xml_time(TimePoint time) {
  return format(time, 'T', "");
}

std::string readable_time(TimePoint time) {
  return format(time, ' ', " UTC");
}

std::optional<TimePoint> parse_xml_time(std::string_view text) {
  if (text.size() == 20 && text.back() == 'Z') text.remove_suffix(1);
  if (text.size() != 19 || text[4] != '-' || text[7] != '-' || text[10] != 'T' || text[13] != ':' ||
      text[16] != ':')
    return std::nullopt;
  int year = 0, month = 0, day = 0, hours = 0, minutes = 0, seconds = 0;
  if (!digits(text, 0, 4, year) || !digits(text, 5, 2, month) || !digits(text, 8, 2, day) ||
      !digits(text, 11, 2, hours) || !digits(text, 14, 2, minutes) || !digits(text, 17, 2, seconds))
    return std::nullopt;
  if (year < 1970 || year > 2199 || hours > 23 || minutes > 59 || seconds > 59) return std::nullopt;
  const std::chrono::year_month_day date{std::chrono::year{year},
                                         std::chrono::month(static_cast<unsigned>(month)),
                                         std::chrono::day(static_cast<unsigned>(day))};
  if (!date.ok()) return std::nullopt;
  return from_civil(year, static_cast<unsigned>(month), static_cast<unsigned>(day), hours, minutes, seconds);
}

TimePoint from_utc_tm(const std::tm& tm) {
  return from_civil(tm.tm_year + 1900, static_cast<unsigned>(tm.tm_mon + 1),
                    static_cast<unsigned>(tm.tm_mday), tm.tm_hour, tm.tm_min, tm.tm_sec);
}

}  // namespace ravon::drivers::dds::keystore
