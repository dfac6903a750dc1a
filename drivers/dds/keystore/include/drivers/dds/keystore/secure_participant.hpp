#pragma once
// How every ravon program joins the DDS domain: as an enclave of an SROS2 keystore (DDS Security), or,
// with no enclave given, unsecured as before.
#include <filesystem>
#include <string>

#include "drivers/dds/participant.hpp"
#include "hal/result.hpp"

namespace ravon::drivers::dds::keystore {

struct SecuritySettings {
  std::filesystem::path keystore;
  std::string enclave;  // a ROS 2 enclave name such as /ravon/vo; empty: unsecured
  bool secured() const { return !enclave.empty() || !keystore.empty(); }
};

// ROS 2's environment fills what `settings` leaves empty, as rcl reads it: with ROS_SECURITY_ENABLE=true,
// the keystore from ROS_SECURITY_KEYSTORE and the enclave from ROS_SECURITY_ENCLAVE.
SecuritySettings with_ros_environment(SecuritySettings settings);

// One line for the program's start: which enclave it runs as, or that it runs unsecured.
std::string describe(const SecuritySettings& settings);
// Logs describe(settings) once: as information when secured, as a warning when not.
void announce(const SecuritySettings& settings);

// Unsecured where `settings` names neither a keystore nor an enclave. Otherwise the enclave's files are
// checked first (open_enclave: the error names the file and what is wrong with it), then the participant
// is made with them; a half-given setting (a keystore without an enclave, or the reverse) is refused.
// Never falls back to an unsecured participant.
hal::Result<Participant> create_participant(const SecuritySettings& settings,
                                            dds_domainid_t domain = DDS_DOMAIN_DEFAULT);

}  // namespace ravon::drivers::dds::keystore
