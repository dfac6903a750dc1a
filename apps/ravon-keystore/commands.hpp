#pragma once
// ravon-keystore's subcommands; each returns the process's exit code (0, or 1 after an error on stderr).
#include <string>
#include <string_view>
#include <vector>

#include "drivers/dds/keystore/keystore.hpp"

namespace ravon::keystore_app {

namespace ks = drivers::dds::keystore;

// The programs whose grants --for knows.
inline constexpr std::string_view kVoPreset = "ravon-vo";
inline constexpr std::string_view kOdomNodePreset = "ravon-odom-node";

struct CreateEnclaveRequest {
  std::string keystore;
  std::string enclave;
  std::vector<std::string> presets;
  ks::Grants extra;
  int days = 365;
};

int create(const std::string& keystore, const ks::KeystoreOptions& options);
int create_enclave(const CreateEnclaveRequest& request);
int list(const std::string& keystore);
int check(const std::string& keystore, const std::string& enclave);

}  // namespace ravon::keystore_app
