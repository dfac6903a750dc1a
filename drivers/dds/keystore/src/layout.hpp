#pragma once
// Where the keystore's files lie (keystore.hpp draws the layout).
#include <filesystem>
#include <string_view>

namespace ravon::drivers::dds::keystore {

struct KeystoreLayout {
  std::filesystem::path root;

  std::filesystem::path identity_ca_certificate() const { return root / "public" / "identity_ca.cert.pem"; }
  std::filesystem::path permissions_ca_certificate() const {
    return root / "public" / "permissions_ca.cert.pem";
  }
  std::filesystem::path identity_ca_key() const { return root / "private" / "identity_ca.key.pem"; }
  std::filesystem::path permissions_ca_key() const { return root / "private" / "permissions_ca.key.pem"; }
  std::filesystem::path enclaves() const { return root / "enclaves"; }
  std::filesystem::path governance_xml() const { return enclaves() / "governance.xml"; }
  std::filesystem::path governance_p7s() const { return enclaves() / "governance.p7s"; }
  // An enclave name already checked by check_enclave_name.
  std::filesystem::path enclave(std::string_view name) const { return enclaves() / name.substr(1); }
};

struct EnclaveLayout {
  std::filesystem::path folder;

  std::filesystem::path certificate() const { return folder / "cert.pem"; }
  std::filesystem::path private_key() const { return folder / "key.pem"; }
  std::filesystem::path identity_ca() const { return folder / "identity_ca.cert.pem"; }
  std::filesystem::path permissions_ca() const { return folder / "permissions_ca.cert.pem"; }
  std::filesystem::path governance() const { return folder / "governance.p7s"; }
  std::filesystem::path permissions_xml() const { return folder / "permissions.xml"; }
  std::filesystem::path permissions() const { return folder / "permissions.p7s"; }
};

}  // namespace ravon::drivers::dds::keystore
