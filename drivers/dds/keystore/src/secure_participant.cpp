#include "drivers/dds/keystore/secure_participant.hpp"

#include <spdlog/spdlog.h>

#include <cstdlib>

#include "drivers/dds/keystore/keystore.hpp"

namespace ravon::drivers::dds::keystore {
namespace {

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

}  // namespace

SecuritySettings with_ros_environment(SecuritySettings settings) {
  if (environment("ROS_SECURITY_ENABLE") != "true") return settings;
  if (settings.keystore.empty()) settings.keystore = environment("ROS_SECURITY_KEYSTORE");
  if (settings.enclave.empty()) settings.enclave = environment("ROS_SECURITY_ENCLAVE");
  return settings;
}

std::string describe(const SecuritySettings& settings) {
  if (!settings.secured())
    return "DDS security is off: no enclave given (dds.security in the rig file, --enclave, or ROS 2's "
           "ROS_SECURITY_* variables), so any computer on the network can join this DDS domain";
  return "DDS security on: enclave " + settings.enclave + " of the keystore " + settings.keystore.string();
}

void announce(const SecuritySettings& settings) {
  if (settings.secured())
    spdlog::info("{}", describe(settings));
  else
    spdlog::warn("{}", describe(settings));
}

hal::Result<Participant> create_participant(const SecuritySettings& settings, dds_domainid_t domain) {
  if (!settings.secured()) return Participant::create(domain);
  if (settings.keystore.empty())
    return hal::make_error(hal::ErrorCode::kConfig,
                           "DDS security: the enclave " + settings.enclave + " needs a keystore");
  if (settings.enclave.empty())
    return hal::make_error(hal::ErrorCode::kConfig,
                           "DDS security: the keystore " + settings.keystore.string() + " needs an enclave");
  auto files = open_enclave(settings.keystore, settings.enclave);
  if (!files) return tl::unexpected(files.error());
  return Participant::create_secured(*files, domain);
}

}  // namespace ravon::drivers::dds::keystore
