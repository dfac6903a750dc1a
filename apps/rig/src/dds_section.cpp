// What ravon-vo publishes: ROS 2 topic names and frame ids, and the DDS Security enclave it runs as. The
// names are checked here by their form only; drivers/dds refuses a topic name it cannot map when the
// publisher is created, and drivers/dds/keystore an enclave it cannot open.
#include "read_helpers.hpp"
#include "sections.hpp"

namespace ravon::rig::detail {
namespace {

void read_topic(YamlSection& section, const std::string& key, std::string& topic) {
  std::string name;
  if (!section.optional(key, name)) return;
  if (name.empty() || name.front() != '/') {
    section.error(key, "expected an absolute ROS 2 topic name such as /vo/odom, got '" + name + "'");
    return;
  }
  topic = name;
}

// tf2 refuses frame ids with a leading '/', and an empty one names no frame.
void read_frame(YamlSection& section, const std::string& key, std::string& frame) {
  std::string name;
  if (!section.optional(key, name)) return;
  if (name.empty() || name.front() == '/' || name.find_first_of(" \t") != std::string::npos) {
    section.error(key, "expected a frame id such as odom (no leading '/', no spaces), got '" + name + "'");
    return;
  }
  frame = name;
}

void read_security(YamlSection section, const std::filesystem::path& base_dir, DdsSecurityConfig& security) {
  read_path(section, "keystore", base_dir, security.keystore, false);
  std::string enclave;
  if (section.optional("enclave", enclave)) {
    if (!enclave.empty() && enclave.front() == '/')
      security.enclave = enclave;
    else
      section.error("enclave", "expected a ROS 2 enclave name such as /ravon/vo, got '" + enclave + "'");
  }
  if (security.keystore.empty() != security.enclave.empty())
    section.error("needs both keystore and enclave, or neither (unsecured)");
  section.finish();
}

}  // namespace

void read_dds(YamlSection section, const std::filesystem::path& base_dir, DdsConfig& dds) {
  section.optional("publish", dds.publish);
  read_topic(section, "vo_topic", dds.vo_topic);
  read_topic(section, "status_topic", dds.status_topic);
  read_topic(section, "tf_topic", dds.tf_topic);
  read_topic(section, "map_topic", dds.map_topic);
  read_topic(section, "time_health_topic", dds.time_health_topic);
  read_frame(section, "odom_frame", dds.odom_frame);
  read_frame(section, "base_frame", dds.base_frame);
  if (dds.odom_frame == dds.base_frame) section.error("base_frame", "must differ from odom_frame");
  read_security(section.section("security"), base_dir, dds.security);
  section.finish();
}

}  // namespace ravon::rig::detail
