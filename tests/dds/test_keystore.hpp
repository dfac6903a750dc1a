#pragma once
// A keystore (drivers/dds/keystore) of one test, in a fresh temporary folder that goes with it.
#include <filesystem>
#include <string>

#include "drivers/dds/keystore/keystore.hpp"
#include "drivers/dds/keystore/secure_participant.hpp"
#include "keystore_test_support.hpp"

namespace ravon::dds_testing {

namespace keystore = drivers::dds::keystore;

class TestKeystore {
 public:
  explicit TestKeystore(keystore::Protection protection = keystore::Protection::kEncrypt)
      : root_(folder_.path() / "keystore") {
    keystore::KeystoreOptions options;
    options.protection = protection;
    created_ = keystore::create_keystore(root_, options);
  }

  const hal::Status& created() const { return created_; }
  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path enclave_folder(const std::string& enclave) const {
    return root_ / "enclaves" / enclave.substr(1);
  }
  hal::Status add(const std::string& enclave, const keystore::Grants& grants,
                  keystore::EnclaveOptions options = {}) const {
    options.grants = grants;
    return keystore::create_enclave(root_, enclave, options);
  }
  keystore::SecuritySettings settings(const std::string& enclave) const { return {root_, enclave}; }

 private:
  keystore_testing::TempFolder folder_;
  std::filesystem::path root_;
  hal::Status created_;
};

}  // namespace ravon::dds_testing
