#pragma once
// The permissions document of DDS Security (omg_shared_ca_permissions.xsd), as far as ravon writes and
// reads it: per grant its subject, validity, the topics it may publish and subscribe, and the default.
// keystore.hpp writes and reads these; this header is for its tests and its fuzz target.
#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include "hal/result.hpp"

namespace ravon::drivers::dds::keystore {

struct PermissionsGrant {
  std::string name;
  std::string subject_name;  // "CN=/ravon/vo"
  // Whole seconds, UTC.
  std::chrono::system_clock::time_point not_before;
  std::chrono::system_clock::time_point not_after;
  // DDS topic names or fnmatch expressions ("rt/odom", "rt/vo/*"), from every allow_rule.
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
  std::string default_rule = "DENY";  // "DENY" or "ALLOW"

  bool operator==(const PermissionsGrant&) const = default;
};

// The document for `grants` (one allow_rule each, domains 0-230), text and attributes XML-escaped.
std::string permissions_xml(const std::vector<PermissionsGrant>& grants);

// Reads a permissions document without expanding entities or loading anything (a DTD is refused). Reads
// dds/permissions/grant: subject_name, validity, allow_rule's publish and subscribe topics and default;
// skips what it does not know (domains, partitions, data tags), and refuses deny_rule, which ravon never
// writes and which a list of the allowed topics would misrepresent. `source` starts every error message.
hal::Result<std::vector<PermissionsGrant>> read_permissions_xml(std::string_view xml,
                                                                const std::string& source);

}  // namespace ravon::drivers::dds::keystore
