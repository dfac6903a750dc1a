#pragma once
// open_enclave's checks, with what they read, for list_enclaves.
#include <filesystem>
#include <string>
#include <string_view>

#include "drivers/dds/keystore/keystore.hpp"
#include "drivers/dds/keystore/permissions_xml.hpp"
#include "time_format.hpp"

namespace ravon::drivers::dds::keystore {

struct CheckedEnclave {
  EnclaveFiles files;
  std::string subject;  // the certificate's, RFC 2253
  TimePoint certificate_not_after;
  PermissionsGrant grant;  // the one for the certificate's subject
};

hal::Result<CheckedEnclave> check_enclave(const std::filesystem::path& root, std::string_view enclave,
                                          TimePoint now);

}  // namespace ravon::drivers::dds::keystore
