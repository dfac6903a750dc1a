#pragma once
// The grid the occupancy-grid tests send: 7 x 5 cells of every kind, its origin off zero and turned.
#include <array>

#include "drivers/dds/occupancy_grid.hpp"

namespace ravon::dds_testing {

inline drivers::dds::OccupancyGridMessage known_grid() {
  using namespace drivers::dds;
  OccupancyGridMessage grid;
  grid.stamp_ns = 1'700'000'123'000'000'042;
  grid.frame_id = "odom";
  grid.resolution_m = 0.05f;
  grid.width = 7;
  grid.height = 5;
  grid.origin_x = -3.5;
  grid.origin_y = 2.25;
  grid.origin_z = 0.125;
  grid.origin_yaw = 0.6;
  constexpr std::array<std::int8_t, 4> kinds{kUnknownCell, kFreeCell, kOccupiedCell, 37};
  for (std::size_t i = 0; i < std::size_t{grid.width} * grid.height; ++i) grid.cells.push_back(kinds[i % 4]);
  return grid;
}

}  // namespace ravon::dds_testing
