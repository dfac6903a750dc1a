// Checking an enclave's files as Cyclone DDS's security plugins will.
#include "certificates.hpp"
#include "checked_enclave.hpp"
#include "enclave_name.hpp"
#include "files.hpp"
#include "layout.hpp"
#include "smime.hpp"

namespace ravon::drivers::dds::keystore {

namespace {

// The enclave's copy of a CA must be the keystore's, or a copied-in foreign identity could carry its own.
hal::Result<X509Ptr> load_ca_copy(const std::filesystem::path& copy, const std::filesystem::path& original) {
  auto ca = load_certificate(copy);
  if (!ca) return ca;
  auto keystore_ca = load_certificate(original);
  if (!keystore_ca) return tl::unexpected(keystore_ca.error());
  if (X509_cmp(ca->get(), keystore_ca->get()) != 0)
    return file_error(copy, "not the keystore's CA certificate (" + original.string() + ")");
  return ca;
}

hal::Result<std::string> verified_document(const std::filesystem::path& file,
                                           const std::filesystem::path& ca_file, X509* ca) {
  auto smime = read_file(file);
  if (!smime) return smime;
  return smime_verify(file, *smime, ca_file, ca);
}

}  // namespace

hal::Result<CheckedEnclave> check_enclave(const std::filesystem::path& root, std::string_view enclave,
                                          TimePoint now) {
  if (auto valid = check_enclave_name(enclave); !valid) return file_error(root, valid.error().message);
  const KeystoreLayout keystore{root};
  const EnclaveLayout layout{keystore.enclave(enclave)};
  std::error_code error;
  if (!std::filesystem::is_directory(layout.folder, error))
    return file_error(layout.folder, "missing: the keystore has no enclave " + std::string(enclave));

  CheckedEnclave checked;
  checked.files = {.identity_ca = layout.identity_ca(),
                   .certificate = layout.certificate(),
                   .private_key = layout.private_key(),
                   .permissions_ca = layout.permissions_ca(),
                   .governance = layout.governance(),
                   .permissions = layout.permissions()};

  auto identity_ca = load_ca_copy(layout.identity_ca(), keystore.identity_ca_certificate());
  if (!identity_ca) return tl::unexpected(identity_ca.error());
  auto certificate = load_certificate(layout.certificate());
  if (!certificate) return tl::unexpected(certificate.error());
  X509* const cert = certificate->get();
  checked.subject = name_text(X509_get_subject_name(cert));
  const std::string expected_subject = "CN=" + std::string(enclave);
  auto expected_name = parse_name(layout.certificate(), expected_subject);
  if (!expected_name) return tl::unexpected(expected_name.error());
  if (X509_NAME_cmp(X509_get_subject_name(cert), expected_name->get()) != 0)
    return file_error(layout.certificate(), "subject mismatch: the certificate is " + checked.subject +
                                                ", the enclave's subject is " + expected_subject);
  if (auto valid = check_valid_at(layout.certificate(), cert, now); !valid)
    return tl::unexpected(valid.error());
  if (auto issued = check_issued_by(layout.certificate(), cert, layout.identity_ca(), identity_ca->get());
      !issued)
    return tl::unexpected(issued.error());
  checked.certificate_not_after = certificate_validity(cert).not_after;

  auto key = load_private_key(layout.private_key());
  if (!key) return tl::unexpected(key.error());
  if (auto matches = check_key_matches(layout.private_key(), key->get(), layout.certificate(), cert);
      !matches)
    return tl::unexpected(matches.error());

  auto permissions_ca = load_ca_copy(layout.permissions_ca(), keystore.permissions_ca_certificate());
  if (!permissions_ca) return tl::unexpected(permissions_ca.error());
  if (auto governance =
          verified_document(layout.governance(), layout.permissions_ca(), permissions_ca->get());
      !governance)
    return tl::unexpected(governance.error());
  auto permissions = verified_document(layout.permissions(), layout.permissions_ca(), permissions_ca->get());
  if (!permissions) return tl::unexpected(permissions.error());
  auto grants = read_permissions_xml(*permissions, layout.permissions().string());
  if (!grants) return tl::unexpected(grants.error());

  std::string granted;
  for (PermissionsGrant& grant : *grants) {
    auto name = parse_name(layout.permissions(), grant.subject_name);
    if (!name) return tl::unexpected(name.error());
    if (X509_NAME_cmp(name->get(), X509_get_subject_name(cert)) == 0) {
      checked.grant = std::move(grant);
      granted.clear();
      break;
    }
    granted += (granted.empty() ? "" : ", ") + grant.subject_name;
  }
  if (!granted.empty())
    return file_error(layout.permissions(), "subject mismatch: the permissions are for " + granted +
                                                ", the certificate (" + layout.certificate().string() +
                                                ") is " + checked.subject);
  if (now < checked.grant.not_before)
    return file_error(layout.permissions(),
                      "the permissions are not valid before " + readable_time(checked.grant.not_before));
  if (now > checked.grant.not_after)
    return file_error(layout.permissions(),
                      "the permissions expired on " + readable_time(checked.grant.not_after));
  return checked;
}

hal::Result<EnclaveFiles> open_enclave(const std::filesystem::path& root, std::string_view enclave) {
  auto checked = check_enclave(root, enclave, std::chrono::system_clock::now());
  if (!checked) return tl::unexpected(checked.error());
  return std::move(checked->files);
}

}  // namespace ravon::drivers::dds::keystore
