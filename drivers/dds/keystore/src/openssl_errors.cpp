#include <openssl/err.h>

#include <climits>

#include "openssl.hpp"

namespace ravon::drivers::dds::keystore {

std::string take_openssl_errors() {
  std::string text;
  const char* data = nullptr;
  int flags = 0;
  while (const unsigned long error = ERR_get_error_all(nullptr, nullptr, nullptr, &data, &flags)) {
    if (!text.empty()) text += "; ";
    const char* reason = ERR_reason_error_string(error);
    text += reason ? reason : "error " + std::to_string(ERR_GET_REASON(error));
    if ((flags & ERR_TXT_STRING) != 0 && data && *data) text += std::string(" (") + data + ")";
  }
  return text.empty() ? "no detail from OpenSSL" : text;
}

BioPtr memory_bio(std::string_view bytes) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) return nullptr;
  return BioPtr(BIO_new_mem_buf(bytes.data(), static_cast<int>(bytes.size())));
}

std::string bio_contents(BIO* bio) {
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio, &data);
  return size > 0 ? std::string(data, static_cast<std::size_t>(size)) : std::string();
}

}  // namespace ravon::drivers::dds::keystore
