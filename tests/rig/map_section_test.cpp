// The rig file's map: section: read into local_map::LocalMapParams, refused with the key that is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rig/rig_config.hpp"

namespace ravon::rig {
namespace map_section_test {

using ::testing::HasSubstr;

constexpr const char* kMapMinimal =
    "source:\n"
    "  kind: sim\n"
    "  scenario: track20\n"
    "can:\n"
    "  backend: none\n";

hal::Result<RigConfig> parse_map(const std::string& text) {
  return parse_rig(text, "rig.yaml", "/rigs");
}

TEST(MapSection, AbsentIsOffWithTheLibrarysDefaults) {
  auto rig = parse_map(kMapMinimal);
  ASSERT_TRUE(rig) << rig.error().message;
  EXPECT_FALSE(rig->map.enabled);
  EXPECT_EQ(rig->map.params.rate_hz, local_map::LocalMapParams{}.rate_hz);
  EXPECT_EQ(rig->map.params.stereo.disparities, local_map::DenseStereoParams{}.disparities);
  EXPECT_EQ(rig->dds.map_topic, "/local_map");
}

TEST(MapSection, EveryGroupIsReadIntoTheParams) {
  auto rig = parse_map(
      std::string(kMapMinimal) +
      "map:\n"
      "  enabled: true\n"
      "  rate_hz: 2.5\n"
      "  stereo:\n    max_width_px: 320\n    disparities: 32\n    block_size: 7\n    uniqueness: 15\n"
      "    speckle_window: 50\n    speckle_range: 3\n    stride: 3\n    max_range_m: 12\n"
      "  mask:\n    enabled: false\n    margin_px: 10\n"
      "  occupancy:\n    resolution_m: 0.2\n    hit_probability: 0.8\n    miss_probability: 0.3\n"
      "    clamp_min: 0.1\n    clamp_max: 0.95\n    occupied_probability: 0.9\n    extent_m: 30\n    "
      "height_window_m: 4\n"
      "    prune_every_m: 2\n"
      "  grid:\n    cell_m: 0.2\n    extent_m: 24\n    min_height_m: 0.3\n    max_height_m: 1.5\n"
      "    ground_cell_m: 2\n    ground_radius_cells: 3\n    ground_outlier_m: 0.2\n"
      "dds:\n  map_topic: /robot/local_map\n");
  ASSERT_TRUE(rig) << rig.error().message;
  const local_map::LocalMapParams& p = rig->map.params;
  EXPECT_TRUE(rig->map.enabled);
  EXPECT_EQ(p.rate_hz, 2.5);
  EXPECT_EQ(p.stereo.max_width_px, 320);
  EXPECT_EQ(p.stereo.disparities, 32);
  EXPECT_EQ(p.stereo.block_size, 7);
  EXPECT_EQ(p.stereo.uniqueness, 15);
  EXPECT_EQ(p.stereo.speckle_window, 50);
  EXPECT_EQ(p.stereo.speckle_range, 3);
  EXPECT_EQ(p.stereo.stride, 3);
  EXPECT_EQ(p.stereo.max_range_m, 12);
  EXPECT_EQ(p.occupancy.occupied_probability, 0.9);
  EXPECT_FALSE(p.mask.enabled);
  EXPECT_EQ(p.mask.margin_px, 10);
  EXPECT_EQ(p.occupancy.resolution_m, 0.2);
  EXPECT_EQ(p.occupancy.hit_probability, 0.8);
  EXPECT_EQ(p.occupancy.miss_probability, 0.3);
  EXPECT_EQ(p.occupancy.clamp_min, 0.1);
  EXPECT_EQ(p.occupancy.clamp_max, 0.95);
  EXPECT_EQ(p.occupancy.extent_m, 30);
  EXPECT_EQ(p.occupancy.height_window_m, 4);
  EXPECT_EQ(p.occupancy.prune_every_m, 2);
  EXPECT_EQ(p.grid.cell_m, 0.2);
  EXPECT_EQ(p.grid.extent_m, 24);
  EXPECT_EQ(p.grid.min_height_m, 0.3);
  EXPECT_EQ(p.grid.max_height_m, 1.5);
  EXPECT_EQ(p.grid.ground_cell_m, 2);
  EXPECT_EQ(p.grid.ground_radius_cells, 3);
  EXPECT_EQ(p.grid.ground_outlier_m, 0.2);
  EXPECT_EQ(rig->dds.map_topic, "/robot/local_map");
}

TEST(MapSection, ABadValueIsRefusedAtItsKeyAndLine) {
  auto rig = parse_map(std::string(kMapMinimal) + "map:\n  stereo:\n    disparities: 40\n");
  ASSERT_FALSE(rig);
  EXPECT_EQ(rig.error().code, hal::ErrorCode::kConfig);
  EXPECT_THAT(rig.error().message,
              HasSubstr("rig.yaml:8:18: map.stereo.disparities: must be a positive multiple of 16"));
}

TEST(MapSection, ATopLevelBadValueAndAnUnknownKeyAreRefused) {
  auto rate = parse_map(std::string(kMapMinimal) + "map:\n  rate_hz: 0\n");
  ASSERT_FALSE(rate);
  EXPECT_THAT(rate.error().message, HasSubstr("map.rate_hz: must be > 0"));
  auto unknown = parse_map(std::string(kMapMinimal) + "map:\n  grid:\n    cell_size: 0.1\n");
  ASSERT_FALSE(unknown);
  EXPECT_THAT(unknown.error().message, HasSubstr("map.grid.cell_size: unknown key"));
}

}  // namespace map_section_test
}  // namespace ravon::rig
