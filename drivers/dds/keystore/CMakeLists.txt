# ravon::dds_keystore: an SROS2-layout keystore for Cyclone DDS's builtin security plugins: the two CAs,
# the signed governance, and per enclave its identity and its signed permissions (keystore.hpp).
find_package(OpenSSL REQUIRED)
find_package(LibXml2 REQUIRED)

ravon_add_library(NAME dds_keystore FOLDER ${CMAKE_CURRENT_SOURCE_DIR} SOURCES
  src/time_format.cpp
  src/files.cpp
  src/openssl_errors.cpp
  src/certificates.cpp
  src/smime.cpp
  src/documents.cpp
  src/permissions_reader.cpp
  src/enclave_name.cpp
  src/keystore.cpp
  src/open_enclave.cpp
  src/list_enclaves.cpp
  src/secure_participant.cpp)
target_link_libraries(ravon_dds_keystore PUBLIC ravon::hal ravon::dds PRIVATE OpenSSL::Crypto LibXml2::LibXml2 spdlog::spdlog)
