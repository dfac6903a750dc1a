#pragma once
// An SROS2-layout keystore (ROS 2's `ros2 security` layout) for DDS Security:
//   KEYSTORE/public/{identity_ca,permissions_ca}.cert.pem    the two CAs' certificates
//   KEYSTORE/private/{identity_ca,permissions_ca}.key.pem    their private keys (mode 0600)
//   KEYSTORE/enclaves/governance.{xml,p7s}                   the domain's rules, signed by the permissions CA
//   KEYSTORE/enclaves/<enclave>/                             one folder per enclave, e.g. enclaves/ravon/vo:
//       cert.pem key.pem                                       its identity, signed by the identity CA
//       identity_ca.cert.pem permissions_ca.cert.pem           the CAs it trusts
//       governance.p7s permissions.{xml,p7s}                   its rules and its grants, signed
// An enclave is a ROS 2 enclave name (ROS_SECURITY_ENCLAVE), such as /ravon/vo.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "drivers/dds/participant.hpp"
#include "hal/result.hpp"

namespace ravon::drivers::dds::keystore {

// Governance's protection of discovery, liveliness and data. kEncrypt is what a vehicle runs; kNone
// (authenticated but in clear) exists for the test that shows the encryption on the wire.
enum class Protection { kNone, kSign, kEncrypt };

struct KeystoreOptions {
  Protection protection = Protection::kEncrypt;
  std::chrono::days ca_validity{3650};
};

// Topics by their ROS 2 names ("/odom"); a trailing "*" grants a whole namespace ("/vo/*").
struct Grants {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

struct EnclaveOptions {
  Grants grants;
  // The certificate and the permissions are valid from not_before for `validity`.
  std::chrono::system_clock::time_point not_before = std::chrono::system_clock::now();
  std::chrono::days validity{365};
};

// Makes a keystore at `root` (refused where one exists).
hal::Status create_keystore(const std::filesystem::path& root, const KeystoreOptions& options = {});
// Adds (or replaces) an enclave: its key, its certificate (subject CN=<enclave>), its signed permissions.
hal::Status create_enclave(const std::filesystem::path& root, std::string_view enclave,
                           const EnclaveOptions& options);

// The grants that ravon's own programs need, by their default topic names.
Grants odom_node_grants();  // ravon-odom-node: publish /odom and /time_health
Grants vo_grants();         // ravon-vo: subscribe /odom; publish /vo/*, /tf, /local_map and /time_health

// An enclave's files, checked: each present and parsing; the certificate signed by the identity CA and
// valid now; the key the certificate's; governance and permissions signed by the permissions CA; the
// permissions' subject the certificate's and their validity covering now. The error names the file and
// what is wrong with it (missing, expired, not yet valid, not signed by this CA, subject mismatch,
// tampered or unsigned).
using EnclaveFiles = drivers::dds::SecurityFiles;
hal::Result<EnclaveFiles> open_enclave(const std::filesystem::path& root, std::string_view enclave);

// What each enclave of a keystore may do, read from its signed permissions.
struct EnclaveSummary {
  std::string enclave;
  std::string subject;
  std::chrono::system_clock::time_point not_after;
  Grants grants;  // ROS 2 names
};
hal::Result<std::vector<EnclaveSummary>> list_enclaves(const std::filesystem::path& root);

}  // namespace ravon::drivers::dds::keystore
