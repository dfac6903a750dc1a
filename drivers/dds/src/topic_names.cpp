#include "drivers/dds/topic_names.hpp"

#include <cctype>

namespace ravon::drivers::dds {

namespace {

bool valid_token(std::string_view token) {
  if (token.empty() || std::isdigit(static_cast<unsigned char>(token.front()))) return false;
  for (const char c : token) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

}  // namespace

hal::Result<std::string> dds_topic_name(std::string_view ros_name) {
  const auto refuse = [&](const char* why) {
    return hal::make_error(hal::ErrorCode::kConfig, "topic name '" + std::string(ros_name) +
                                                        "' is not an absolute ROS 2 name: " + why);
  };
  if (ros_name.empty() || ros_name.front() != '/') return refuse("it must start with '/'");
  std::string_view rest = ros_name.substr(1);
  while (true) {
    const auto slash = rest.find('/');
    if (!valid_token(rest.substr(0, slash)))
      return refuse("each part needs letters, digits or '_', and must not start with a digit");
    if (slash == std::string_view::npos) break;
    rest = rest.substr(slash + 1);
  }
  return "rt" + std::string(ros_name);
}

}  // namespace ravon::drivers::dds
