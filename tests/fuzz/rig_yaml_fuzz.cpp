// The rig YAML loader (parse_rig): any text either becomes a RigConfig or is refused with a message.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rig/rig_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto rig = ravon::rig::parse_rig(text, "fuzz.yaml", "/rigs");
  if (!rig && rig.error().message.empty()) std::abort();  // a refusal must say why
  return 0;
}
