#pragma once
// Typed reads on top of YamlSection that every rig section shares: names of enums, ranges, times in
// milliseconds, paths relative to the rig file.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "rig/yaml_section.hpp"

namespace ravon::rig::detail {

template <typename T>
std::string shown(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

template <typename E, std::size_t N>
using EnumNames = std::array<std::pair<const char*, E>, N>;

template <typename E, std::size_t N>
std::string names_of(const EnumNames<E, N>& names) {
  std::string all;
  for (const auto& [name, value] : names) all += (all.empty() ? "" : ", ") + std::string(name);
  return all;
}

template <typename E, std::size_t N>
const char* name_of(const EnumNames<E, N>& names, E value) {
  for (const auto& [name, candidate] : names)
    if (candidate == value) return name;
  return "unknown";
}

// Reads an enum by name; returns whether one was read.
template <typename E, std::size_t N>
bool read_enum(YamlSection& section, const std::string& key, E& value, const EnumNames<E, N>& names,
               bool required) {
  std::string name;
  if (!(required ? section.required(key, name) : section.optional(key, name))) return false;
  for (const auto& [candidate, candidate_value] : names) {
    if (name == candidate) {
      value = candidate_value;
      return true;
    }
  }
  section.error(key, "expected one of " + names_of(names) + ", got '" + name + "'");
  return false;
}

template <typename T>
void read_positive(YamlSection& section, const std::string& key, T& value, bool required = false) {
  T read_value = value;
  const bool read = required ? section.required(key, read_value) : section.optional(key, read_value);
  if (!read) return;
  if (read_value > T{0}) {
    value = read_value;
  } else {
    section.error(key, "must be positive, got " + shown(read_value));
  }
}

template <typename T>
void read_at_least(YamlSection& section, const std::string& key, T& value, T minimum, bool required = false) {
  T read_value = value;
  const bool read = required ? section.required(key, read_value) : section.optional(key, read_value);
  if (!read) return;
  if (read_value >= minimum) {
    value = read_value;
  } else {
    section.error(key, "must be at least " + shown(minimum) + ", got " + shown(read_value));
  }
}

template <typename T>
void read_fraction(YamlSection& section, const std::string& key, T& value) {
  T read_value = value;
  if (!section.optional(key, read_value)) return;
  if (read_value >= 0 && read_value <= 1) {
    value = read_value;
  } else {
    section.error(key, "must lie in [0, 1], got " + shown(read_value));
  }
}

// A time of at most a day, given in milliseconds (a fraction allowed), into nanoseconds.
inline bool read_ms_as_ns(YamlSection& section, const std::string& key, std::int64_t& ns,
                          bool required = false) {
  double ms = 0;
  const bool read = required ? section.required(key, ms) : section.optional(key, ms);
  if (!read) return false;
  constexpr double kDayMs = 86'400'000.0;
  if (!(ms >= 0 && ms <= kDayMs)) {
    section.error(key, "must lie in [0, " + shown(kDayMs) + "] ms, got " + shown(ms));
    return false;
  }
  ns = std::llround(ms * 1e6);
  return true;
}

inline void read_ms(YamlSection& section, const std::string& key, std::chrono::milliseconds& value) {
  std::int64_t ns = 0;
  if (read_ms_as_ns(section, key, ns)) value = std::chrono::milliseconds(ns / 1'000'000);
}

inline void read_ms(YamlSection& section, const std::string& key, std::chrono::nanoseconds& value) {
  std::int64_t ns = 0;
  if (read_ms_as_ns(section, key, ns)) value = std::chrono::nanoseconds(ns);
}

// A path; a relative one resolves against base_dir (the rig file's folder).
inline bool read_path(YamlSection& section, const std::string& key, const std::filesystem::path& base_dir,
                      std::filesystem::path& path, bool required) {
  std::string text;
  const bool read = required ? section.required(key, text) : section.optional(key, text);
  if (!read) return false;
  if (text.empty()) {
    section.error(key, "must not be empty");
    return false;
  }
  const std::filesystem::path given(text);
  path = given.is_absolute() ? given : (base_dir / given).lexically_normal();
  return true;
}

}  // namespace ravon::rig::detail
