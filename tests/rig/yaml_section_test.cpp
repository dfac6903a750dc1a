#include "rig/yaml_section.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace ravon::rig {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

struct Parsed {
  std::shared_ptr<YamlErrors> errors = std::make_shared<YamlErrors>("rig.yaml");
  YamlSection top;
  explicit Parsed(const std::string& text) : top(YAML::Load(text), "", errors) {}
};

TEST(YamlSection, ReadsNestedValuesAndReportsNothingWhenAllKeysAreKnown) {
  Parsed p("camera:\n  rate: 30.5\n  serial: 'A1'\n  roi: [0, 0, 640, 480]\n");
  auto camera = p.top.section("camera", true);
  double rate = 0;
  std::string serial;
  std::vector<int> roi;
  camera.required("rate", rate);
  camera.required("serial", serial);
  camera.optional("roi", roi);
  camera.finish();
  p.top.finish();
  EXPECT_TRUE(p.errors->empty()) << p.errors->joined();
  EXPECT_DOUBLE_EQ(rate, 30.5);
  EXPECT_EQ(serial, "A1");
  EXPECT_THAT(roi, ElementsAre(0, 0, 640, 480));
}

TEST(YamlSection, UnknownKeyNamesFileLineAndPath) {
  Parsed p("camera:\n  rate: 30\n  rtae: 31\n");
  auto camera = p.top.section("camera");
  double rate = 0;
  camera.required("rate", rate);
  camera.finish();
  ASSERT_EQ(p.errors->messages().size(), 1u);
  EXPECT_EQ(p.errors->messages()[0], "rig.yaml:3:3: camera.rtae: unknown key");
}

TEST(YamlSection, WrongTypeAndMissingRequiredAreBothReported) {
  Parsed p("wheels:\n  radius: big\n");
  auto wheels = p.top.section("wheels");
  double radius = 0.3;
  int ticks = 0;
  wheels.required("radius", radius);
  wheels.required("ticks_per_rev", ticks);
  ASSERT_EQ(p.errors->messages().size(), 2u);
  EXPECT_THAT(p.errors->messages()[0],
              HasSubstr("rig.yaml:2:11: wheels.radius: expected a number, got 'big'"));
  EXPECT_THAT(p.errors->messages()[1], HasSubstr("wheels.ticks_per_rev: required key is missing"));
  EXPECT_DOUBLE_EQ(radius, 0.3) << "a value that could not be read keeps its default";
}

TEST(YamlSection, WholeNumberRefusesFractionAndSequenceItemsCarryTheirIndex) {
  Parsed p("cameras:\n  - serial: L\n    packet_size: 1500.5\n  - serial: R\n");
  auto cameras = p.top.sequence("cameras", true);
  ASSERT_EQ(cameras.size(), 2u);
  int packet = 0;
  cameras[0].optional("packet_size", packet);
  cameras[1].finish();
  ASSERT_EQ(p.errors->messages().size(), 2u);
  EXPECT_THAT(p.errors->messages()[0], HasSubstr("cameras[0].packet_size: expected a whole number"));
  EXPECT_THAT(p.errors->messages()[1], HasSubstr("cameras[1].serial: unknown key"));
}

TEST(YamlSection, ScalarWhereAMapBelongsIsAnError) {
  Parsed p("time: 5\n");
  p.top.section("time");
  ASSERT_EQ(p.errors->messages().size(), 1u);
  EXPECT_THAT(p.errors->messages()[0], HasSubstr("time: expected a map of keys"));
}

TEST(YamlSection, NonScalarKeyIsReportedNotThrown) {  // found by fuzz_rig_yaml
  Parsed p("a: 1\n[x]: 2\n");
  int a = 0;
  p.top.required("a", a);
  p.top.finish();
  ASSERT_EQ(p.errors->messages().size(), 1u);
  EXPECT_THAT(p.errors->messages()[0], HasSubstr("rig.yaml:2:1: (top): keys must be plain names"));
}

TEST(ParseYaml, SyntaxErrorNamesFileAndLine) {
  auto parsed = parse_yaml("a: 1\nb: [1, 2\n", "bad.yaml");
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error().code, hal::ErrorCode::kConfig);
  EXPECT_THAT(parsed.error().message, HasSubstr("bad.yaml:3:"));
}

TEST(ParseYaml, MissingFileIsAnIoError) {
  auto loaded = load_yaml_file("/nonexistent/rig.yaml");
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().code, hal::ErrorCode::kIo);
  EXPECT_THAT(loaded.error().message, HasSubstr("/nonexistent/rig.yaml"));
}

}  // namespace
}  // namespace ravon::rig
