#pragma once
// EC P-256 keys and the keystore's X.509 certificates: the two self-signed CAs and the enclaves'
// identities. Every error names `file`, the file the object is (or is to be) stored in.
#include <filesystem>
#include <string>
#include <string_view>

#include "hal/result.hpp"
#include "openssl.hpp"
#include "time_format.hpp"

namespace ravon::drivers::dds::keystore {

struct Validity {
  TimePoint not_before;
  TimePoint not_after;
};

hal::Result<PkeyPtr> generate_key(const std::filesystem::path& file);

enum class CaRole {
  kIdentity,     // signs only certificates
  kPermissions,  // signs certificates and, itself, the governance and permissions documents
};
hal::Result<X509Ptr> make_ca_certificate(const std::filesystem::path& file, std::string_view common_name,
                                         EVP_PKEY* key, const Validity& validity, CaRole role);
// Subject CN=<common_name>, CA:FALSE, issued by `ca`.
hal::Result<X509Ptr> make_leaf_certificate(const std::filesystem::path& file, std::string_view common_name,
                                           EVP_PKEY* key, X509* ca, EVP_PKEY* ca_key,
                                           const Validity& validity);

hal::Result<std::string> certificate_pem(const std::filesystem::path& file, X509* certificate);
// Unencrypted PKCS#8 ("BEGIN PRIVATE KEY"), as Cyclone's authentication plugin reads it.
hal::Result<std::string> private_key_pem(const std::filesystem::path& file, EVP_PKEY* key);

hal::Result<X509Ptr> load_certificate(const std::filesystem::path& file);
hal::Result<PkeyPtr> load_private_key(const std::filesystem::path& file);

Validity certificate_validity(X509* certificate);
// "the certificate expired on ..." / "the certificate is not valid before ...".
hal::Status check_valid_at(const std::filesystem::path& file, X509* certificate, TimePoint now);
// The chain from `certificate` to `ca` (the only trusted certificate), checked as X509_verify_cert does.
hal::Status check_issued_by(const std::filesystem::path& file, X509* certificate,
                            const std::filesystem::path& ca_file, X509* ca);
hal::Status check_key_matches(const std::filesystem::path& key_file, EVP_PKEY* key,
                              const std::filesystem::path& certificate_file, X509* certificate);

// RFC 2253 text of a name ("CN=/ravon/vo").
std::string name_text(const X509_NAME* name);
// A distinguished name as the permissions write it: "CN=/ravon/vo" or "CN=a,O=b" (no escaped commas).
hal::Result<X509NamePtr> parse_name(const std::filesystem::path& file, std::string_view text);

}  // namespace ravon::drivers::dds::keystore
