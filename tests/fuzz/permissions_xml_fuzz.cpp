// The permissions-XML reader (read_permissions_xml): any text either becomes grants or is refused with a
// message naming the source; grants it reads, written again, read back the same.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "drivers/dds/keystore/permissions_xml.hpp"
#include "fuzz_input.hpp"

namespace ks = ravon::drivers::dds::keystore;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.xml";
  auto grants = ks::read_permissions_xml(text, source);
  if (!grants) {
    ravon::fuzz::require(grants.error().message.starts_with(source + ": "), "a refusal names the source");
    return 0;
  }
  ravon::fuzz::require(!grants->empty(), "a document read has a grant");
  auto again = ks::read_permissions_xml(ks::permissions_xml(*grants), source);
  ravon::fuzz::require(again.has_value(), "what the writer writes, the reader reads");
  ravon::fuzz::require(*again == *grants, "the grants survive a write and a read");
  return 0;
}
