#include "smime.hpp"

#include <openssl/err.h>

#include "files.hpp"

namespace ravon::drivers::dds::keystore {

namespace {

enum class Failure { kOther, kSigner, kContent };

// Empties the error queue, noting whether the signer's chain or the digest/signature was refused.
Failure classify_verify_errors(std::string& detail) {
  Failure failure = Failure::kOther;
  unsigned long error = 0;
  const char* data = nullptr;
  int flags = 0;
  while ((error = ERR_get_error_all(nullptr, nullptr, nullptr, &data, &flags)) != 0) {
    if (ERR_GET_LIB(error) == ERR_LIB_PKCS7) {
      const int reason = ERR_GET_REASON(error);
      if (reason == PKCS7_R_CERTIFICATE_VERIFY_ERROR) {
        failure = Failure::kSigner;
        if ((flags & ERR_TXT_STRING) != 0 && data) detail = data;
      } else if ((reason == PKCS7_R_DIGEST_FAILURE || reason == PKCS7_R_SIGNATURE_FAILURE) &&
                 failure == Failure::kOther) {
        failure = Failure::kContent;
      }
    }
    if (failure == Failure::kOther) {
      const char* reason = ERR_reason_error_string(error);
      if (!detail.empty()) detail += "; ";
      detail += reason ? reason : "unknown OpenSSL error";
    }
  }
  return failure;
}

}  // namespace

hal::Result<std::string> smime_sign(const std::filesystem::path& file, std::string_view document,
                                    X509* signer, EVP_PKEY* signer_key) {
  constexpr int kFlags = PKCS7_DETACHED | PKCS7_TEXT;
  ERR_clear_error();
  BioPtr data = memory_bio(document);
  if (!data) return file_error(file, "the document is too large to sign");
  const Pkcs7Ptr signature(PKCS7_sign(signer, signer_key, nullptr, data.get(), kFlags));
  if (!signature) return file_error(file, "cannot sign: " + take_openssl_errors());
  // PKCS7_sign read `data` to its end; SMIME_write_PKCS7 writes the document again beside the signature.
  data = memory_bio(document);
  const BioPtr out(BIO_new(BIO_s_mem()));
  if (!data || !out || SMIME_write_PKCS7(out.get(), signature.get(), data.get(), kFlags) != 1)
    return file_error(file, "cannot write S/MIME: " + take_openssl_errors());
  return bio_contents(out.get());
}

hal::Result<std::string> smime_verify(const std::filesystem::path& file, std::string_view smime,
                                      const std::filesystem::path& ca_file, X509* ca) {
  ERR_clear_error();
  const BioPtr in = memory_bio(smime);
  BIO* content_raw = nullptr;
  const Pkcs7Ptr signature(in ? SMIME_read_PKCS7(in.get(), &content_raw) : nullptr);
  const BioPtr content(content_raw);
  if (!signature)
    return file_error(file, "not an S/MIME signed document (unsigned?): " + take_openssl_errors());
  if (!PKCS7_type_is_signed(signature.get())) return file_error(file, "the S/MIME document is not signed");

  const X509StorePtr store(X509_STORE_new());
  const BioPtr out(BIO_new(BIO_s_mem()));
  if (!store || !out || X509_STORE_add_cert(store.get(), ca) != 1)
    return file_error(file, "cannot set up the signature check: " + take_openssl_errors());
  ERR_clear_error();
  if (PKCS7_verify(signature.get(), nullptr, store.get(), content.get(), out.get(), PKCS7_TEXT) == 1)
    return bio_contents(out.get());

  std::string detail;
  switch (classify_verify_errors(detail)) {
    case Failure::kSigner:
      return file_error(file, "not signed by the permissions CA " + ca_file.string() +
                                  (detail.empty() ? std::string() : " (" + detail + ")"));
    case Failure::kContent:
      return file_error(file, "tampered: the signed text does not match its signature");
    case Failure::kOther:
      break;
  }
  return file_error(file, "the S/MIME signature does not verify: " + detail);
}

}  // namespace ravon::drivers::dds::keystore
