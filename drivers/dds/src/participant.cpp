#include "drivers/dds/participant.hpp"

#include <array>
#include <string>
#include <system_error>

#include "drivers/dds/qos.hpp"

namespace ravon::drivers::dds {

hal::Result<Participant> Participant::create(dds_domainid_t domain) {
  auto entity = adopt(dds_create_participant(domain, nullptr, nullptr), "dds_create_participant");
  if (!entity) return tl::unexpected(entity.error());
  return Participant(std::move(*entity));
}

namespace {

struct Plugin {
  const char* property;  // dds.sec.<property>.library.{path,init,finalize}
  const char* file;      // where Debian's libddsc0debian installs it (RAVON_DDS_SECURITY_PLUGIN_DIR)
  const char* init;
  const char* finalize;
};

constexpr std::array<Plugin, 3> kPlugins{{
    {"auth", "libdds_security_auth.so", "init_authentication", "finalize_authentication"},
    {"access", "libdds_security_ac.so", "init_access_control", "finalize_access_control"},
    {"crypto", "libdds_security_crypto.so", "init_crypto", "finalize_crypto"},
}};

std::string file_uri(const std::filesystem::path& path) {
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(path, ec);
  return "file:" + (ec ? path : absolute).string();
}

}  // namespace

hal::Result<Participant> Participant::create_secured(const SecurityFiles& files, dds_domainid_t domain) {
  const std::filesystem::path plugin_dir = RAVON_DDS_SECURITY_PLUGIN_DIR;
  const QosPtr qos(dds_create_qos());
  for (const Plugin& plugin : kPlugins) {
    const std::filesystem::path library = plugin_dir / plugin.file;
    if (!std::filesystem::exists(library))
      return hal::make_error(hal::ErrorCode::kConfig, "the DDS Security plugin " + library.string() +
                                                          " is missing (Debian package libddsc0debian)");
    const std::string prefix = std::string("dds.sec.") + plugin.property + ".library.";
    dds_qset_prop(qos.get(), (prefix + "path").c_str(), library.c_str());
    dds_qset_prop(qos.get(), (prefix + "init").c_str(), plugin.init);
    dds_qset_prop(qos.get(), (prefix + "finalize").c_str(), plugin.finalize);
  }
  dds_qset_prop(qos.get(), "dds.sec.auth.identity_ca", file_uri(files.identity_ca).c_str());
  dds_qset_prop(qos.get(), "dds.sec.auth.identity_certificate", file_uri(files.certificate).c_str());
  dds_qset_prop(qos.get(), "dds.sec.auth.private_key", file_uri(files.private_key).c_str());
  dds_qset_prop(qos.get(), "dds.sec.access.permissions_ca", file_uri(files.permissions_ca).c_str());
  dds_qset_prop(qos.get(), "dds.sec.access.governance", file_uri(files.governance).c_str());
  dds_qset_prop(qos.get(), "dds.sec.access.permissions", file_uri(files.permissions).c_str());
  auto entity = adopt(dds_create_participant(domain, qos.get(), nullptr),
                      "dds_create_participant with DDS Security (identity " + files.certificate.string() +
                          ", permissions " + files.permissions.string() + ")");
  if (!entity) return tl::unexpected(entity.error());
  return Participant(std::move(*entity));
}

}  // namespace ravon::drivers::dds
