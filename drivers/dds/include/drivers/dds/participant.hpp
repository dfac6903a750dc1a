#pragma once
// A domain participant. Cyclone reads its configuration (CYCLONEDDS_URI) when the first participant of a
// domain is created in the process: set the variable before that (drivers/dds/config/loopback.xml for tests).
#include <filesystem>

#include "drivers/dds/entity.hpp"

namespace ravon::drivers::dds {

// The files of one DDS Security identity (an SROS2 enclave; drivers/dds/keystore makes and checks them).
struct SecurityFiles {
  std::filesystem::path identity_ca;
  std::filesystem::path certificate;
  std::filesystem::path private_key;
  std::filesystem::path permissions_ca;
  std::filesystem::path governance;   // governance.p7s
  std::filesystem::path permissions;  // permissions.p7s
};

class Participant {
 public:
  static hal::Result<Participant> create(dds_domainid_t domain = DDS_DOMAIN_DEFAULT);
  // A participant with DDS Security (authentication, access control, cryptography) on these files, through
  // the builtin plugins that Debian's libddsc0debian installs. Never falls back to an unsecured one.
  static hal::Result<Participant> create_secured(const SecurityFiles& files,
                                                 dds_domainid_t domain = DDS_DOMAIN_DEFAULT);
  dds_entity_t get() const { return entity_.get(); }

 private:
  explicit Participant(Entity entity) : entity_(std::move(entity)) {}
  Entity entity_;
};

}  // namespace ravon::drivers::dds
