#include "commands.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

namespace ravon::keystore_app {

namespace {

int fail(const hal::Error& error) {
  spdlog::error("{}", error.message);
  return 1;
}

void append_unique(std::vector<std::string>& to, const std::vector<std::string>& from) {
  for (const std::string& topic : from) {
    if (std::find(to.begin(), to.end(), topic) == to.end()) to.push_back(topic);
  }
}

std::string until(std::chrono::system_clock::time_point time) {
  return fmt::format("{:%Y-%m-%d %H:%M:%S} UTC", std::chrono::floor<std::chrono::seconds>(time));
}

}  // namespace

int create(const std::string& keystore, const ks::KeystoreOptions& options) {
  if (auto made = ks::create_keystore(keystore, options); !made) return fail(made.error());
  fmt::print("created keystore {} (CAs valid for {} days)\n", keystore, options.ca_validity.count());
  return 0;
}

int create_enclave(const CreateEnclaveRequest& request) {
  ks::EnclaveOptions options;
  options.validity = std::chrono::days{request.days};
  for (const std::string& preset : request.presets) {
    const ks::Grants grants = preset == kVoPreset ? ks::vo_grants() : ks::odom_node_grants();
    append_unique(options.grants.publish, grants.publish);
    append_unique(options.grants.subscribe, grants.subscribe);
  }
  append_unique(options.grants.publish, request.extra.publish);
  append_unique(options.grants.subscribe, request.extra.subscribe);
  if (auto made = ks::create_enclave(request.keystore, request.enclave, options); !made)
    return fail(made.error());
  fmt::print("created enclave {} in {} (valid for {} days)\n", request.enclave, request.keystore,
             request.days);
  return 0;
}

int list(const std::string& keystore) {
  auto enclaves = ks::list_enclaves(keystore);
  if (!enclaves) return fail(enclaves.error());
  if (enclaves->empty()) fmt::print("no enclaves in {}\n", keystore);
  for (const ks::EnclaveSummary& enclave : *enclaves) {
    fmt::print("{}\n  subject:     {}\n  valid until: {}\n", enclave.enclave, enclave.subject,
               until(enclave.not_after));
    if (!enclave.grants.publish.empty())
      fmt::print("  publish:     {}\n", fmt::join(enclave.grants.publish, " "));
    if (!enclave.grants.subscribe.empty())
      fmt::print("  subscribe:   {}\n", fmt::join(enclave.grants.subscribe, " "));
  }
  return 0;
}

int check(const std::string& keystore, const std::string& enclave) {
  auto files = ks::open_enclave(keystore, enclave);
  if (!files) return fail(files.error());
  fmt::print("ok\n");
  for (const auto& [what, path] :
       {std::pair{"identity CA", &files->identity_ca}, std::pair{"certificate", &files->certificate},
        std::pair{"private key", &files->private_key}, std::pair{"permissions CA", &files->permissions_ca},
        std::pair{"governance", &files->governance}, std::pair{"permissions", &files->permissions}})
    fmt::print("  {:15} {}\n", what, path->string());
  return 0;
}

}  // namespace ravon::keystore_app
