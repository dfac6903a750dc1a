#include "rig/yaml_section.hpp"

#include <fstream>
#include <sstream>

namespace ravon::rig {

hal::Result<YAML::Node> parse_yaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return hal::make_error(hal::ErrorCode::kConfig, file + ":" + std::to_string(e.mark.line + 1) + ":" +
                                                        std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

hal::Result<YAML::Node> load_yaml_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return hal::make_error(hal::ErrorCode::kIo, file.string() + ": cannot open for reading");
  std::stringstream text;
  text << in.rdbuf();
  return parse_yaml(text.str(), file.string());
}

void YamlErrors::add(const YAML::Mark& mark, const std::string& path, const std::string& what) {
  std::string where = file_;
  if (!mark.is_null()) where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  messages_.push_back(where + ": " + path + ": " + what);
}

std::string YamlErrors::joined() const {
  std::string all;
  for (const auto& message : messages_) all += (all.empty() ? "" : "\n") + message;
  return all;
}

YamlSection::YamlSection(YAML::Node node, std::string path, std::shared_ptr<YamlErrors> errors)
    : node_(std::move(node)), path_(std::move(path)), errors_(std::move(errors)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    errors_->add(node_.Mark(), path_.empty() ? "(top)" : path_, "expected a map of keys");
    keys_unavailable_ = true;
  }
}

bool YamlSection::has(const std::string& key) const {
  return node_.IsMap() && node_[key];
}

std::string YamlSection::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlSection::error(const std::string& key, const std::string& what) {
  const YAML::Node& map = node_;
  const YAML::Node node = has(key) ? map[key] : map;
  errors_->add(node.Mark(), child_path(key), what);
}

void YamlSection::error(const std::string& what) {
  errors_->add(node_.Mark(), path_.empty() ? "(top)" : path_, what);
}

YAML::Node YamlSection::child(const std::string& key, bool required) {
  consumed_.insert(key);
  if (!has(key)) {
    if (required && !keys_unavailable_)
      errors_->add(node_.Mark(), child_path(key), "required key is missing");
    return YAML::Node(YAML::NodeType::Undefined);
  }
  const YAML::Node& map = node_;  // const lookup: the non-const operator[] would insert the key
  return map[key];
}

YamlSection YamlSection::section(const std::string& key, bool required) {
  YAML::Node node = child(key, required);
  YamlSection nested(node ? node : YAML::Node(YAML::NodeType::Null), child_path(key), errors_);
  nested.keys_unavailable_ = nested.keys_unavailable_ || !node || keys_unavailable_;
  return nested;
}

std::vector<YamlSection> YamlSection::sequence(const std::string& key, bool required) {
  std::vector<YamlSection> items;
  YAML::Node node = child(key, required);
  if (!node) return items;
  if (!node.IsSequence()) {
    errors_->add(node.Mark(), child_path(key), "expected a list");
    return items;
  }
  for (std::size_t i = 0; i < node.size(); ++i)
    items.emplace_back(node[i], child_path(key) + "[" + std::to_string(i) + "]", errors_);
  return items;
}

void YamlSection::finish() {
  if (!node_.IsMap()) return;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) {
      errors_->add(entry.first.Mark(), path_.empty() ? "(top)" : path_, "keys must be plain names");
      continue;
    }
    const auto& key = entry.first.Scalar();
    if (!consumed_.contains(key)) errors_->add(entry.first.Mark(), child_path(key), "unknown key");
  }
}

}  // namespace ravon::rig
