#include "certificates.hpp"

#include <openssl/err.h>
#include <openssl/pem.h>

#include "files.hpp"

namespace ravon::drivers::dds::keystore {

namespace {

tl::unexpected<hal::Error> openssl_error(const std::filesystem::path& file, std::string_view what) {
  return file_error(file, std::string(what) + ": " + take_openssl_errors());
}

hal::Status add_extension(const std::filesystem::path& file, X509* certificate, X509* issuer, int nid,
                          const char* value) {
  X509V3_CTX context;
  X509V3_set_ctx(&context, issuer, certificate, nullptr, nullptr, 0);
  const X509ExtensionPtr extension(X509V3_EXT_conf_nid(nullptr, &context, nid, value));
  if (!extension || X509_add_ext(certificate, extension.get(), -1) != 1)
    return openssl_error(file, std::string("cannot add the extension ") + OBJ_nid2sn(nid) + "=" + value);
  return {};
}

// A random positive 159-bit serial (RFC 5280 allows 20 octets).
hal::Status set_random_serial(const std::filesystem::path& file, X509* certificate) {
  const BignumPtr number(BN_new());
  if (!number || BN_rand(number.get(), 159, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) != 1)
    return openssl_error(file, "cannot draw a serial number");
  const Asn1IntegerPtr serial(BN_to_ASN1_INTEGER(number.get(), nullptr));
  if (!serial || X509_set_serialNumber(certificate, serial.get()) != 1)
    return openssl_error(file, "cannot set the serial number");
  return {};
}

// Everything but the extensions that depend on the issuer, and the signature.
hal::Result<X509Ptr> certificate_body(const std::filesystem::path& file, std::string_view common_name,
                                      EVP_PKEY* key, const Validity& validity) {
  X509Ptr certificate(X509_new());
  const X509NamePtr subject(X509_NAME_new());
  if (!certificate || !subject) return openssl_error(file, "cannot make a certificate");
  if (X509_set_version(certificate.get(), X509_VERSION_3) != 1 ||
      X509_NAME_add_entry_by_txt(subject.get(), "CN", MBSTRING_UTF8,
                                 reinterpret_cast<const unsigned char*>(common_name.data()),
                                 static_cast<int>(common_name.size()), -1, 0) != 1 ||
      X509_set_subject_name(certificate.get(), subject.get()) != 1 ||
      !ASN1_TIME_set(X509_getm_notBefore(certificate.get()),
                     std::chrono::system_clock::to_time_t(
                         std::chrono::floor<std::chrono::seconds>(validity.not_before))) ||
      !ASN1_TIME_set(X509_getm_notAfter(certificate.get()),
                     std::chrono::system_clock::to_time_t(
                         std::chrono::floor<std::chrono::seconds>(validity.not_after))) ||
      X509_set_pubkey(certificate.get(), key) != 1)
    return openssl_error(file, "cannot fill in the certificate");
  if (auto serial = set_random_serial(file, certificate.get()); !serial)
    return tl::unexpected(serial.error());
  return certificate;
}

hal::Status sign(const std::filesystem::path& file, X509* certificate, EVP_PKEY* issuer_key) {
  if (X509_sign(certificate, issuer_key, EVP_sha256()) <= 0)
    return openssl_error(file, "cannot sign the certificate");
  return {};
}

}  // namespace

hal::Result<PkeyPtr> generate_key(const std::filesystem::path& file) {
  const PkeyCtxPtr context(EVP_PKEY_CTX_new_from_name(nullptr, "EC", nullptr));
  EVP_PKEY* key = nullptr;
  if (!context || EVP_PKEY_keygen_init(context.get()) != 1 ||
      EVP_PKEY_CTX_set_group_name(context.get(), "prime256v1") != 1 ||
      EVP_PKEY_generate(context.get(), &key) != 1)
    return openssl_error(file, "cannot generate an EC prime256v1 key");
  return PkeyPtr(key);
}

hal::Result<X509Ptr> make_ca_certificate(const std::filesystem::path& file, std::string_view common_name,
                                         EVP_PKEY* key, const Validity& validity, CaRole role) {
  auto certificate = certificate_body(file, common_name, key, validity);
  if (!certificate) return certificate;
  X509* const self = certificate->get();
  if (X509_set_issuer_name(self, X509_get_subject_name(self)) != 1)
    return openssl_error(file, "cannot set the issuer");
  // OpenSSL's S/MIME verification checks the signer for the smime_sign purpose, which a key usage without
  // digitalSignature fails: the permissions CA signs the documents itself, so it needs it.
  const char* key_usage = role == CaRole::kPermissions ? "critical,keyCertSign,cRLSign,digitalSignature"
                                                       : "critical,keyCertSign,cRLSign";
  for (const auto& [nid, value] :
       {std::pair{NID_basic_constraints, "critical,CA:TRUE"}, std::pair{NID_key_usage, key_usage},
        std::pair{NID_subject_key_identifier, "hash"},
        std::pair{NID_authority_key_identifier, "keyid:always"}}) {
    if (auto added = add_extension(file, self, self, nid, value); !added)
      return tl::unexpected(added.error());
  }
  if (auto signed_ = sign(file, self, key); !signed_) return tl::unexpected(signed_.error());
  return certificate;
}

hal::Result<X509Ptr> make_leaf_certificate(const std::filesystem::path& file, std::string_view common_name,
                                           EVP_PKEY* key, X509* ca, EVP_PKEY* ca_key,
                                           const Validity& validity) {
  auto certificate = certificate_body(file, common_name, key, validity);
  if (!certificate) return certificate;
  X509* const leaf = certificate->get();
  if (X509_set_issuer_name(leaf, X509_get_subject_name(ca)) != 1)
    return openssl_error(file, "cannot set the issuer");
  for (const auto& [nid, value] :
       {std::pair{NID_basic_constraints, "critical,CA:FALSE"},
        std::pair{NID_key_usage, "critical,digitalSignature"}, std::pair{NID_subject_key_identifier, "hash"},
        std::pair{NID_authority_key_identifier, "keyid:always"}}) {
    if (auto added = add_extension(file, leaf, ca, nid, value); !added) return tl::unexpected(added.error());
  }
  if (auto signed_ = sign(file, leaf, ca_key); !signed_) return tl::unexpected(signed_.error());
  return certificate;
}

hal::Result<std::string> certificate_pem(const std::filesystem::path& file, X509* certificate) {
  const BioPtr out(BIO_new(BIO_s_mem()));
  if (!out || PEM_write_bio_X509(out.get(), certificate) != 1) return openssl_error(file, "cannot write PEM");
  return bio_contents(out.get());
}

hal::Result<std::string> private_key_pem(const std::filesystem::path& file, EVP_PKEY* key) {
  const BioPtr out(BIO_new(BIO_s_mem()));
  if (!out || PEM_write_bio_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1)
    return openssl_error(file, "cannot write PEM");
  return bio_contents(out.get());
}

hal::Result<X509Ptr> load_certificate(const std::filesystem::path& file) {
  auto text = read_file(file);
  if (!text) return tl::unexpected(text.error());
  const BioPtr in = memory_bio(*text);
  ERR_clear_error();
  X509Ptr certificate(in ? PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!certificate) return openssl_error(file, "not a PEM certificate");
  return certificate;
}

hal::Result<PkeyPtr> load_private_key(const std::filesystem::path& file) {
  auto text = read_file(file);
  if (!text) return tl::unexpected(text.error());
  const BioPtr in = memory_bio(*text);
  ERR_clear_error();
  // An empty passphrase callback: an encrypted key fails instead of prompting on the terminal.
  PkeyPtr key(in ? PEM_read_bio_PrivateKey(
                       in.get(), nullptr, [](char*, int, int, void*) { return 0; }, nullptr)
                 : nullptr);
  if (!key) return openssl_error(file, "not an unencrypted PEM private key");
  return key;
}

Validity certificate_validity(X509* certificate) {
  const auto convert = [](const ASN1_TIME* time) {
    std::tm tm{};
    return ASN1_TIME_to_tm(time, &tm) == 1 ? from_utc_tm(tm) : TimePoint{};
  };
  return {convert(X509_get0_notBefore(certificate)), convert(X509_get0_notAfter(certificate))};
}

hal::Status check_valid_at(const std::filesystem::path& file, X509* certificate, TimePoint now) {
  const Validity validity = certificate_validity(certificate);
  if (now < validity.not_before)
    return file_error(file, "the certificate is not valid before " + readable_time(validity.not_before));
  if (now > validity.not_after)
    return file_error(file, "the certificate expired on " + readable_time(validity.not_after));
  return {};
}

hal::Status check_issued_by(const std::filesystem::path& file, X509* certificate,
                            const std::filesystem::path& ca_file, X509* ca) {
  const X509StorePtr store(X509_STORE_new());
  const X509StoreCtxPtr context(X509_STORE_CTX_new());
  if (!store || !context || X509_STORE_add_cert(store.get(), ca) != 1 ||
      X509_STORE_CTX_init(context.get(), store.get(), certificate, nullptr) != 1)
    return openssl_error(file, "cannot set up the certificate check");
  if (X509_verify_cert(context.get()) != 1) {
    ERR_clear_error();
    return file_error(file, "not signed by the identity CA " + ca_file.string() + ": " +
                                X509_verify_cert_error_string(X509_STORE_CTX_get_error(context.get())));
  }
  return {};
}

hal::Status check_key_matches(const std::filesystem::path& key_file, EVP_PKEY* key,
                              const std::filesystem::path& certificate_file, X509* certificate) {
  if (X509_check_private_key(certificate, key) != 1) {
    ERR_clear_error();
    return file_error(key_file, "this key is not the certificate's (" + certificate_file.string() + ")");
  }
  return {};
}

std::string name_text(const X509_NAME* name) {
  const BioPtr out(BIO_new(BIO_s_mem()));
  if (!out || X509_NAME_print_ex(out.get(), name, 0, XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB) < 0) return {};
  return bio_contents(out.get());
}

hal::Result<X509NamePtr> parse_name(const std::filesystem::path& file, std::string_view text) {
  X509NamePtr name(X509_NAME_new());
  if (!name) return openssl_error(file, "cannot make a name");
  while (!text.empty()) {
    const std::string_view part = text.substr(0, text.find(','));
    text.remove_prefix(std::min(text.size(), part.size() + 1));
    const auto equals = part.find('=');
    const auto trim = [](std::string_view s) {
      while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
      while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
      return s;
    };
    if (equals == std::string_view::npos)
      return file_error(file, "the subject name '" + std::string(part) + "' is not of the form KEY=value");
    const std::string key(trim(part.substr(0, equals)));
    const std::string_view value = trim(part.substr(equals + 1));
    ERR_clear_error();
    if (X509_NAME_add_entry_by_txt(name.get(), key.c_str(), MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>(value.data()),
                                   static_cast<int>(value.size()), -1, 0) != 1)
      return openssl_error(file, "the subject name has an unknown attribute '" + key + "'");
  }
  return name;
}

}  // namespace ravon::drivers::dds::keystore
