#include "drivers/dds/occupancy_grid.hpp"

#include <cmath>
#include <limits>

namespace ravon::drivers::dds {

hal::Status validate(const OccupancyGridMessage& grid) {
  const auto refuse = [](const std::string& why) {
    return hal::make_error(hal::ErrorCode::kInvalidData, "occupancy grid: " + why);
  };
  if (grid.frame_id.empty()) return refuse("frame_id is empty");
  if (!(grid.resolution_m > 0) || !std::isfinite(grid.resolution_m))
    return refuse("resolution_m " + std::to_string(grid.resolution_m) + " is not positive and finite");
  if (!std::isfinite(grid.origin_x) || !std::isfinite(grid.origin_y) || !std::isfinite(grid.origin_z) ||
      !std::isfinite(grid.origin_yaw))
    return refuse("the origin has a value that is not finite");
  const std::uint64_t expected = std::uint64_t{grid.width} * grid.height;
  const std::string size = "width x height = " + std::to_string(grid.width) + " x " +
                           std::to_string(grid.height) + " = " + std::to_string(expected);
  if (expected == 0) return refuse("no cells (" + size + ")");
  if (grid.cells.size() != expected)
    return refuse("cells has " + std::to_string(grid.cells.size()) + " values, " + size);
  // The DDS sequence counts its elements in 32 bits.
  if (expected > std::numeric_limits<std::uint32_t>::max())
    return refuse(size + " cells are more than a nav_msgs/OccupancyGrid holds");
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    const std::int8_t cell = grid.cells[i];
    if (cell == kUnknownCell || (cell >= kFreeCell && cell <= kOccupiedCell)) continue;
    return refuse("cell " + std::to_string(i) + " (row " + std::to_string(i / grid.width) + ", column " +
                  std::to_string(i % grid.width) + ") is " + std::to_string(cell) +
                  "; a cell is -1 (unknown) or 0 (free) to 100 (occupied)");
  }
  return {};
}

}  // namespace ravon::drivers::dds
