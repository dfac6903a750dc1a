#pragma once
// The governance and permissions documents as S/MIME, as `openssl smime -sign -text` writes them (a
// detached signature over text/plain), which is what Cyclone DDS's access control plugin reads.
#include <filesystem>
#include <string>
#include <string_view>

#include "hal/result.hpp"
#include "openssl.hpp"

namespace ravon::drivers::dds::keystore {

hal::Result<std::string> smime_sign(const std::filesystem::path& file, std::string_view document,
                                    X509* signer, EVP_PKEY* signer_key);

// The signed document, once its signature is checked against `ca`, the only trusted certificate.
// Distinguishes content that does not match its signature ("tampered") from a signature by someone else.
hal::Result<std::string> smime_verify(const std::filesystem::path& file, std::string_view smime,
                                      const std::filesystem::path& ca_file, X509* ca);

}  // namespace ravon::drivers::dds::keystore
