#pragma once
// Strict reading of a YAML configuration: every key is either consumed or reported as unknown, and every
// error names the file, the line and the key path ("rig.yaml:12:5: cameras.left.rate: expected a number").
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "hal/result.hpp"

namespace ravon::rig {

template <typename T>
std::string expected_type() {
  if constexpr (std::is_same_v<T, bool>) {
    return "true or false";
  } else if constexpr (std::is_arithmetic_v<T>) {
    return std::is_integral_v<T> ? "a whole number" : "a number";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "a string";
  } else {
    return "a list of " + expected_type<typename T::value_type>();
  }
}

// Parses YAML text; a syntax error comes back as kConfig naming file, line and column.
hal::Result<YAML::Node> parse_yaml(const std::string& text, const std::string& file);
hal::Result<YAML::Node> load_yaml_file(const std::filesystem::path& file);

class YamlErrors {
 public:
  explicit YamlErrors(std::string file) : file_(std::move(file)) {}
  void add(const YAML::Mark& mark, const std::string& path, const std::string& what);
  bool empty() const { return messages_.empty(); }
  const std::vector<std::string>& messages() const { return messages_; }
  std::string joined() const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> messages_;
};

class YamlSection {
 public:
  YamlSection(YAML::Node node, std::string path, std::shared_ptr<YamlErrors> errors);

  bool has(const std::string& key) const;
  const std::string& path() const { return path_; }
  YAML::Mark mark() const { return node_.Mark(); }

  // Both return whether a value was read into `value` (absent or refused: false, value unchanged).
  template <typename T>
  bool required(const std::string& key, T& value) {
    return read(key, value, true);
  }
  template <typename T>
  bool optional(const std::string& key, T& value) {
    return read(key, value, false);
  }
  // A nested map; an absent optional section reads as empty (all defaults).
  YamlSection section(const std::string& key, bool required = false);
  // Each element of a sequence that must be maps.
  std::vector<YamlSection> sequence(const std::string& key, bool required = false);
  void error(const std::string& key, const std::string& what);
  // A problem of this section as a whole (values that do not fit together).
  void error(const std::string& what);
  // Reports every key of this map that nobody read.
  void finish();

 private:
  template <typename T>
  bool read(const std::string& key, T& value, bool required);
  std::string child_path(const std::string& key) const;
  YAML::Node child(const std::string& key, bool required);

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<YamlErrors> errors_;
  std::set<std::string> consumed_;
  // The section is absent or not a map, which is reported (or allowed) once: its keys are not missed again.
  bool keys_unavailable_ = false;
};

template <typename T>
bool all_finite(const T& value) {
  if constexpr (std::is_floating_point_v<T>) {
    return std::isfinite(value);
  } else if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
    return true;
  } else {
    for (const auto& element : value)
      if (!all_finite(element)) return false;
    return true;
  }
}

template <typename T>
bool YamlSection::read(const std::string& key, T& value, bool required) {
  YAML::Node node = child(key, required);
  if (!node) return false;
  try {
    T read_value = node.as<T>();
    if (!all_finite(read_value)) {
      errors_->add(node.Mark(), child_path(key), "expected finite numbers, got '" + YAML::Dump(node) + "'");
      return false;
    }
    value = std::move(read_value);
    return true;
  } catch (const YAML::Exception&) {
    errors_->add(node.Mark(), child_path(key),
                 "expected " + expected_type<T>() + ", got '" + YAML::Dump(node) + "'");
    return false;
  }
}

}  // namespace ravon::rig
