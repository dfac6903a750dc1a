#include "enclave_name.hpp"

#include <cctype>

#include "drivers/dds/topic_names.hpp"

namespace ravon::drivers::dds::keystore {

hal::Status check_enclave_name(std::string_view enclave) {
  const auto refuse = [&] {
    return hal::make_error(
        hal::ErrorCode::kConfig,
        "enclave name '" + std::string(enclave) +
            "' is not of the form /a/b_c ('/', then '/'-separated parts of letters, digits "
            "and '_')");
  };
  if (enclave.size() < 2 || enclave.front() != '/') return refuse();
  std::string_view rest = enclave.substr(1);
  while (true) {
    const std::string_view token = rest.substr(0, rest.find('/'));
    if (token.empty()) return refuse();
    for (const char c : token) {
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return refuse();
    }
    if (token.size() == rest.size()) return {};
    rest.remove_prefix(token.size() + 1);
  }
}

hal::Result<std::string> dds_topic_expression(std::string_view ros_name) {
  if (!ros_name.ends_with('*')) return dds_topic_name(ros_name);
  // A namespace ("/vo/*") or a name prefix ("/vo_*"): the part before the '*' must be a ROS 2 name.
  std::string_view prefix = ros_name.substr(0, ros_name.size() - 1);
  const bool whole_namespace = prefix.ends_with('/');
  if (whole_namespace) prefix.remove_suffix(1);
  if (prefix.empty() && whole_namespace) return std::string("rt/*");
  auto mapped = dds_topic_name(prefix);
  if (!mapped) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "topic '" + std::string(ros_name) +
                               "': only a trailing '*' after a ROS 2 name is allowed (" +
                               mapped.error().message + ")");
  }
  return *mapped + (whole_namespace ? "/*" : "*");
}

std::string ros_topic_expression(std::string_view dds_name) {
  if (dds_name.starts_with("rt/")) dds_name.remove_prefix(2);
  return std::string(dds_name);
}

}  // namespace ravon::drivers::dds::keystore
