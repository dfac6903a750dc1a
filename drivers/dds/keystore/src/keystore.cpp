// Making keystores and enclaves.
#include "drivers/dds/keystore/keystore.hpp"

#include <algorithm>

#include "certificates.hpp"
#include "documents.hpp"
#include "drivers/dds/keystore/permissions_xml.hpp"
#include "drivers/dds/topic_names.hpp"
#include "enclave_name.hpp"
#include "files.hpp"
#include "layout.hpp"
#include "smime.hpp"

namespace ravon::drivers::dds::keystore {

namespace {

constexpr std::chrono::days kMaxValidity{36500};

struct Ca {
  X509Ptr certificate;
  PkeyPtr key;
};

hal::Status write_ca(const std::filesystem::path& certificate_file, const std::filesystem::path& key_file,
                     std::string_view common_name, const Validity& validity, CaRole role, Ca& ca) {
  auto key = generate_key(key_file);
  if (!key) return tl::unexpected(key.error());
  auto certificate = make_ca_certificate(certificate_file, common_name, key->get(), validity, role);
  if (!certificate) return tl::unexpected(certificate.error());
  auto key_pem = private_key_pem(key_file, key->get());
  if (!key_pem) return tl::unexpected(key_pem.error());
  auto certificate_pem_text = certificate_pem(certificate_file, certificate->get());
  if (!certificate_pem_text) return tl::unexpected(certificate_pem_text.error());
  if (auto written = write_file(key_file, *key_pem, kPrivateMode); !written) return written;
  if (auto written = write_file(certificate_file, *certificate_pem_text); !written) return written;
  ca = {std::move(*certificate), std::move(*key)};
  return {};
}

hal::Result<Ca> load_ca(const std::filesystem::path& certificate_file,
                        const std::filesystem::path& key_file) {
  auto certificate = load_certificate(certificate_file);
  if (!certificate) return tl::unexpected(certificate.error());
  auto key = load_private_key(key_file);
  if (!key) return tl::unexpected(key.error());
  if (auto matches = check_key_matches(key_file, key->get(), certificate_file, certificate->get()); !matches)
    return tl::unexpected(matches.error());
  return Ca{std::move(*certificate), std::move(*key)};
}

hal::Status write_signed(const std::filesystem::path& xml_file, const std::filesystem::path& p7s_file,
                         const std::string& document, const Ca& signer) {
  auto signed_document = smime_sign(p7s_file, document, signer.certificate.get(), signer.key.get());
  if (!signed_document) return tl::unexpected(signed_document.error());
  if (auto written = write_file(xml_file, document); !written) return written;
  return write_file(p7s_file, *signed_document);
}

hal::Status check_root_is_free(const KeystoreLayout& layout) {
  std::error_code error;
  const auto status = std::filesystem::status(layout.root, error);
  if (status.type() == std::filesystem::file_type::not_found) return {};
  if (error) return file_error(layout.root, "cannot look at it: " + error.message());
  if (std::filesystem::exists(layout.identity_ca_certificate(), error) ||
      std::filesystem::exists(layout.enclaves(), error))
    return file_error(layout.root, "a keystore exists here; refusing to replace it");
  if (!std::filesystem::is_directory(status) || !std::filesystem::is_empty(layout.root, error) || error)
    return file_error(layout.root, "exists and is not an empty folder; a keystore needs a new or empty one");
  return {};
}

hal::Result<std::vector<std::string>> dds_topics(const std::filesystem::path& folder,
                                                 const std::vector<std::string>& ros_names) {
  std::vector<std::string> topics;
  for (const std::string& name : ros_names) {
    auto topic = dds_topic_expression(name);
    if (!topic) return file_error(folder, topic.error().message);
    if (std::find(topics.begin(), topics.end(), *topic) == topics.end()) topics.push_back(std::move(*topic));
  }
  return topics;
}

}  // namespace

hal::Status create_keystore(const std::filesystem::path& root, const KeystoreOptions& options) {
  const KeystoreLayout layout{root};
  if (options.ca_validity <= std::chrono::days{0} || options.ca_validity > kMaxValidity)
    return file_error(root, "the CAs' validity must be 1 to 36500 days, not " +
                                std::to_string(options.ca_validity.count()));
  if (auto vacant = check_root_is_free(layout); !vacant) return vacant;
  for (const auto& folder : {root / "public", root / "private", layout.enclaves()}) {
    if (auto made = make_directories(folder); !made) return made;
  }
  std::error_code error;
  std::filesystem::permissions(root / "private", std::filesystem::perms::owner_all, error);
  if (error) return file_error(root / "private", "cannot make it private: " + error.message());

  const TimePoint now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
  const Validity validity{now, now + options.ca_validity};
  Ca identity_ca;
  Ca permissions_ca;
  if (auto made = write_ca(layout.identity_ca_certificate(), layout.identity_ca_key(), "ravon identity CA",
                           validity, CaRole::kIdentity, identity_ca);
      !made)
    return made;
  if (auto made = write_ca(layout.permissions_ca_certificate(), layout.permissions_ca_key(),
                           "ravon permissions CA", validity, CaRole::kPermissions, permissions_ca);
      !made)
    return made;
  return write_signed(layout.governance_xml(), layout.governance_p7s(), governance_xml(options.protection),
                      permissions_ca);
}

hal::Status create_enclave(const std::filesystem::path& root, std::string_view enclave,
                           const EnclaveOptions& options) {
  const KeystoreLayout layout{root};
  if (auto valid = check_enclave_name(enclave); !valid) return file_error(root, valid.error().message);
  const EnclaveLayout files{layout.enclave(enclave)};
  if (options.validity <= std::chrono::days{0} || options.validity > kMaxValidity)
    return file_error(files.folder, "the validity must be 1 to 36500 days, not " +
                                        std::to_string(options.validity.count()));
  auto publish = dds_topics(files.folder, options.grants.publish);
  if (!publish) return tl::unexpected(publish.error());
  auto subscribe = dds_topics(files.folder, options.grants.subscribe);
  if (!subscribe) return tl::unexpected(subscribe.error());
  if (publish->empty() && subscribe->empty())
    return file_error(files.folder, "no topics to publish or subscribe: an enclave needs at least one grant");

  auto identity_ca = load_ca(layout.identity_ca_certificate(), layout.identity_ca_key());
  if (!identity_ca) return tl::unexpected(identity_ca.error());
  auto permissions_ca = load_ca(layout.permissions_ca_certificate(), layout.permissions_ca_key());
  if (!permissions_ca) return tl::unexpected(permissions_ca.error());

  const TimePoint not_before = std::chrono::floor<std::chrono::seconds>(options.not_before);
  const Validity validity{not_before, not_before + options.validity};
  const std::string subject = "CN=" + std::string(enclave);
  auto key = generate_key(files.private_key());
  if (!key) return tl::unexpected(key.error());
  auto certificate = make_leaf_certificate(files.certificate(), enclave, key->get(),
                                           identity_ca->certificate.get(), identity_ca->key.get(), validity);
  if (!certificate) return tl::unexpected(certificate.error());
  auto key_pem = private_key_pem(files.private_key(), key->get());
  if (!key_pem) return tl::unexpected(key_pem.error());
  auto certificate_pem_text = certificate_pem(files.certificate(), certificate->get());
  if (!certificate_pem_text) return tl::unexpected(certificate_pem_text.error());

  PermissionsGrant grant;
  grant.name = std::string(enclave);
  grant.subject_name = subject;
  grant.not_before = validity.not_before;
  grant.not_after = validity.not_after;
  grant.publish = std::move(*publish);
  grant.subscribe = std::move(*subscribe);

  if (auto made = make_directories(files.folder); !made) return made;
  if (auto written = write_file(files.private_key(), *key_pem, kPrivateMode); !written) return written;
  if (auto written = write_file(files.certificate(), *certificate_pem_text); !written) return written;
  if (auto written = write_signed(files.permissions_xml(), files.permissions(), permissions_xml({grant}),
                                  *permissions_ca);
      !written)
    return written;
  for (const auto& [from, to] : {std::pair{layout.governance_p7s(), files.governance()},
                                 std::pair{layout.identity_ca_certificate(), files.identity_ca()},
                                 std::pair{layout.permissions_ca_certificate(), files.permissions_ca()}}) {
    if (auto copied = copy_bytes(from, to); !copied) return copied;
  }
  return {};
}

Grants odom_node_grants() {
  return {.publish = {std::string(kWheelOdometryTopic), std::string(kTimeHealthTopic)}, .subscribe = {}};
}

Grants vo_grants() {
  return {
      .publish = {"/vo/*", std::string(kTfTopic), std::string(kLocalMapTopic), std::string(kTimeHealthTopic)},
      .subscribe = {std::string(kWheelOdometryTopic)}};
}

}  // namespace ravon::drivers::dds::keystore
