#pragma once
// OccupancyGridMessage <-> nav_msgs/OccupancyGrid.
// - header.stamp is stamp_ns; info.map_load_time the same, since a rolling local map is made anew with
//   every grid.
// - info.origin is the pose (origin_x, origin_y, origin_z) with the quaternion of origin_yaw.
// - data is cells, in the same order (ROS's: row-major, row 0 at the origin).
#include "drivers/dds/message_types.hpp"
#include "drivers/dds/occupancy_grid.hpp"
#include "hal/result.hpp"

namespace ravon::drivers::dds {

// `out`'s frame id and cells point into `grid`, which must outlive `out`'s use (a write).
void to_ros_occupancy_grid(const OccupancyGridMessage& grid, OccupancyGridMsg& out);

// kInvalidData when the origin's orientation is not a unit quaternion about z, header.stamp.nanosec is not
// below 1e9, or the grid does not pass validate().
hal::Result<OccupancyGridMessage> occupancy_grid_from_ros(const OccupancyGridMsg& message);

}  // namespace ravon::drivers::dds
