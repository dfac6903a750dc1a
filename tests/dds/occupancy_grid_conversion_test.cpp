// OccupancyGridMessage <-> nav_msgs/OccupancyGrid, without DDS.
#include "drivers/dds/occupancy_grid_conversion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "occupancy_grid_pattern.hpp"

namespace ravon::drivers::dds {
namespace {

using dds_testing::known_grid;

TEST(OccupancyGridConversion, FillsTheMessageAsRos2LaysItOut) {
  const OccupancyGridMessage grid = known_grid();
  OccupancyGridMsg message{};
  to_ros_occupancy_grid(grid, message);
  EXPECT_EQ(message.header.stamp.sec, 1'700'000'123);
  EXPECT_EQ(message.header.stamp.nanosec, 42u);
  EXPECT_STREQ(message.header.frame_id, "odom");
  EXPECT_EQ(message.info.map_load_time.sec, message.header.stamp.sec);
  EXPECT_EQ(message.info.map_load_time.nanosec, message.header.stamp.nanosec);
  EXPECT_EQ(message.info.resolution, 0.05f);
  EXPECT_EQ(message.info.width, 7u);
  EXPECT_EQ(message.info.height, 5u);
  EXPECT_EQ(message.info.origin.position.x, -3.5);
  EXPECT_EQ(message.info.origin.position.y, 2.25);
  EXPECT_EQ(message.info.origin.position.z, 0.125);
  EXPECT_EQ(message.info.origin.orientation.x, 0);
  EXPECT_EQ(message.info.origin.orientation.y, 0);
  EXPECT_DOUBLE_EQ(message.info.origin.orientation.z, std::sin(0.3));
  EXPECT_DOUBLE_EQ(message.info.origin.orientation.w, std::cos(0.3));
  ASSERT_EQ(message.data._length, 35u);
  EXPECT_EQ(message.data._buffer, grid.cells.data()) << "the cells are lent, not copied";
  EXPECT_FALSE(message.data._release);
}

TEST(OccupancyGridConversion, RoundTripsAGrid) {
  const OccupancyGridMessage grid = known_grid();
  OccupancyGridMsg message{};
  to_ros_occupancy_grid(grid, message);
  const auto back = occupancy_grid_from_ros(message);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->stamp_ns, grid.stamp_ns);
  EXPECT_EQ(back->frame_id, grid.frame_id);
  EXPECT_EQ(back->resolution_m, grid.resolution_m);
  EXPECT_EQ(back->width, grid.width);
  EXPECT_EQ(back->height, grid.height);
  EXPECT_EQ(back->origin_x, grid.origin_x);
  EXPECT_EQ(back->origin_y, grid.origin_y);
  EXPECT_EQ(back->origin_z, grid.origin_z);
  EXPECT_NEAR(back->origin_yaw, grid.origin_yaw, 1e-12);
  EXPECT_EQ(back->cells, grid.cells);
}

TEST(OccupancyGridConversion, ValidateTakesEveryCellValueRos2Allows) {
  OccupancyGridMessage grid = known_grid();
  grid.cells.assign(grid.cells.size(), kFreeCell);
  for (const std::int8_t value : {kUnknownCell, kFreeCell, std::int8_t{1}, std::int8_t{99}, kOccupiedCell}) {
    grid.cells[3] = value;
    EXPECT_TRUE(validate(grid)) << int{value};
  }
}

TEST(OccupancyGridConversion, RefusesWhatTheGridCannotHoldAndSaysWhy) {
  const OccupancyGridMessage grid = known_grid();
  const auto refusal = [&](auto&& spoil) {
    OccupancyGridMsg message{};
    to_ros_occupancy_grid(grid, message);
    spoil(message);
    const auto back = occupancy_grid_from_ros(message);
    EXPECT_FALSE(back);
    return back ? std::string() : back.error().message;
  };
  EXPECT_EQ(refusal([](OccupancyGridMsg& m) {
              m.info.origin.orientation = {0.1, 0, 0, std::sqrt(0.99)};
            }),
            "nav_msgs/OccupancyGrid: info.origin.orientation is not a rotation about z");
  EXPECT_NE(refusal([](OccupancyGridMsg& m) {
              m.info.origin.orientation = {0, 0, 0, 0};
            }).find("info.origin.orientation is not a unit quaternion"),
            std::string::npos);
  EXPECT_NE(refusal([](OccupancyGridMsg& m) {
              m.header.stamp.nanosec = 1'000'000'000u;
            }).find("header.stamp.nanosec 1000000000 is not below 1e9"),
            std::string::npos);
  std::vector<std::int8_t> sent = grid.cells;
  sent[9] = 120;
  EXPECT_EQ(refusal([&](OccupancyGridMsg& m) { m.data._buffer = sent.data(); }),
            "occupancy grid: cell 9 (row 1, column 2) is 120; a cell is -1 (unknown) or 0 (free) to 100 "
            "(occupied)");
}

}  // namespace
}  // namespace ravon::drivers::dds
