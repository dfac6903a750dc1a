#pragma once
// An occupancy grid as ravon hands it to DDS (nav_msgs/OccupancyGrid on the wire;
// occupancy_grid_conversion.hpp). A value of drivers/dds with no DDS types in it, for the code that builds
// the map.
#include <cstdint>
#include <string>
#include <vector>

#include "hal/result.hpp"

namespace ravon::drivers::dds {

inline constexpr std::int8_t kUnknownCell = -1;
inline constexpr std::int8_t kFreeCell = 0;
inline constexpr std::int8_t kOccupiedCell = 100;

struct OccupancyGridMessage {
  std::int64_t stamp_ns = 0;  // system time, ns since the epoch (header.stamp)
  std::string frame_id = "odom";
  float resolution_m = 0;    // the side of a cell
  std::uint32_t width = 0;   // cells along the origin's x axis
  std::uint32_t height = 0;  // cells along its y axis
  // The pose of cell (0, 0)'s outer corner in frame_id, as ROS's MapMetaData.origin: a yaw about z.
  double origin_x = 0, origin_y = 0, origin_z = 0;
  double origin_yaw = 0;
  // Row-major (cells[row * width + column]), row 0 at the origin. kFreeCell to kOccupiedCell is the
  // probability of occupation in percent; kUnknownCell: not observed.
  std::vector<std::int8_t> cells;
};

// kInvalidData naming what is wrong: an empty frame_id, a resolution that is not positive and finite, an
// origin that is not finite, no cells, cells.size() other than width * height, or a cell value outside
// {kUnknownCell, kFreeCell..kOccupiedCell}.
hal::Status validate(const OccupancyGridMessage& grid);

}  // namespace ravon::drivers::dds
