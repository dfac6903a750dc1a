#pragma once
// Every DDS test runs on the repository's loopback configuration, set before the first participant.
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace ravon::dds_testing {

inline void use_loopback_config() {
  setenv("CYCLONEDDS_URI", "file://" RAVON_SOURCE_DIR "/drivers/dds/config/loopback.xml", 1);
}

// A topic name of this test process alone, so that test binaries running at once do not hear each other.
inline std::string private_topic(const std::string& base) {
  return "/ravon_test_" + std::to_string(getpid()) + base;
}

}  // namespace ravon::dds_testing
