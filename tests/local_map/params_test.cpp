#include "local_map/params.hpp"

#include <gtest/gtest.h>

namespace ravon::local_map {
namespace {

TEST(LocalMapParams, TheDefaultsPass) {
  EXPECT_TRUE(validate(LocalMapParams{}));
}

TEST(LocalMapParams, ABadValueIsRefusedByItsKey) {
  const auto refused = [](auto change) {
    LocalMapParams params;
    change(params);
    const hal::Status status = validate(params);
    EXPECT_FALSE(status);
    return status ? std::string() : status.error().message;
  };
  EXPECT_NE(refused([](LocalMapParams& p) { p.stereo.disparities = 40; }).find("map.stereo.disparities"),
            std::string::npos);
  EXPECT_NE(refused([](LocalMapParams& p) { p.rate_hz = 0; }).find("map.rate_hz"), std::string::npos);
  EXPECT_NE(refused([](LocalMapParams& p) { p.grid.max_height_m = 0.1; }).find("map.grid.min_height_m"),
            std::string::npos);
  EXPECT_NE(refused([](LocalMapParams& p) { p.occupancy.extent_m = 20; }).find("map.occupancy.extent_m"),
            std::string::npos);
  EXPECT_NE(refused([](LocalMapParams& p) { p.grid.cell_m = 0.05; }).find("map.grid.cell_m"),
            std::string::npos);
}

}  // namespace
}  // namespace ravon::local_map
