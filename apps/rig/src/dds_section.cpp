// What ravon-vo publishes: ROS 2 topic names and frame ids. The names are checked here by their form only;
// drivers/dds refuses a topic name it cannot map when the publisher is created.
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

}  // namespace

void read_dds(YamlSection section, DdsConfig& dds) {
  section.optional("publish", dds.publish);
  read_topic(section, "vo_topic", dds.vo_topic);
  read_topic(section, "status_topic", dds.status_topic);
  read_topic(section, "tf_topic", dds.tf_topic);
  read_topic(section, "map_topic", dds.map_topic);
  read_frame(section, "odom_frame", dds.odom_frame);
  read_frame(section, "base_frame", dds.base_frame);
  if (dds.odom_frame == dds.base_frame) section.error("base_frame", "must differ from odom_frame");
  section.finish();
}

}  // namespace ravon::rig::detail
