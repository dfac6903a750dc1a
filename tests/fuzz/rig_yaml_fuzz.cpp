// The rig YAML reader: any text either parses and is walked strictly, or is refused with a message.
#include <cstdint>
#include <string>

#include "rig/yaml_section.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto node = ravon::rig::parse_yaml(text, "fuzz.yaml");
  if (!node) return 0;
  auto errors = std::make_shared<ravon::rig::YamlErrors>("fuzz.yaml");
  ravon::rig::YamlSection top(*node, "", errors);
  auto cameras = top.sequence("cameras");
  for (auto& camera : cameras) {
    std::string serial;
    double rate = 0;
    camera.required("serial", serial);
    camera.optional("rate", rate);
    camera.finish();
  }
  auto wheels = top.section("wheels");
  std::vector<double> radii;
  wheels.optional("radii", radii);
  wheels.finish();
  top.finish();
  return 0;
}
