#include "drivers/dds/occupancy_grid_conversion.hpp"

#include <cmath>
#include <string>

#include "drivers/dds/quaternion.hpp"
#include "drivers/dds/ros_time.hpp"

namespace ravon::drivers::dds {

void to_ros_occupancy_grid(const OccupancyGridMessage& grid, OccupancyGridMsg& out) {
  out.header.stamp = to_ros_time(hal::SystemTime{grid.stamp_ns});
  out.header.frame_id = const_cast<char*>(grid.frame_id.c_str());  // dds_write only reads it
  out.info.map_load_time = out.header.stamp;
  out.info.resolution = grid.resolution_m;
  out.info.width = grid.width;
  out.info.height = grid.height;
  const Quaternion q = quaternion_from_yaw(grid.origin_yaw);
  out.info.origin.position = {grid.origin_x, grid.origin_y, grid.origin_z};
  out.info.origin.orientation = {q.x, q.y, q.z, q.w};
  out.data._maximum = out.data._length = static_cast<std::uint32_t>(grid.cells.size());
  out.data._buffer = const_cast<std::int8_t*>(grid.cells.data());  // borrowed: dds_write only reads it
  out.data._release = false;
}

hal::Result<OccupancyGridMessage> occupancy_grid_from_ros(const OccupancyGridMsg& message) {
  const auto refuse = [](const std::string& why) {
    return hal::make_error(hal::ErrorCode::kInvalidData, "nav_msgs/OccupancyGrid: " + why);
  };
  const auto& o = message.info.origin.orientation;
  const double norm = std::sqrt(o.x * o.x + o.y * o.y + o.z * o.z + o.w * o.w);
  if (!(std::abs(norm - 1) <= kUnitQuaternionTolerance))
    return refuse("info.origin.orientation is not a unit quaternion (norm " + std::to_string(norm) + ")");
  if (std::abs(o.x) > kPlanarTolerance || std::abs(o.y) > kPlanarTolerance)
    return refuse("info.origin.orientation is not a rotation about z");
  if (message.header.stamp.nanosec >= 1'000'000'000u)
    return refuse("header.stamp.nanosec " + std::to_string(message.header.stamp.nanosec) +
                  " is not below 1e9");

  const auto& p = message.info.origin.position;
  OccupancyGridMessage grid;
  grid.stamp_ns = from_ros_time(message.header.stamp).ns;
  grid.frame_id = message.header.frame_id != nullptr ? message.header.frame_id : "";
  grid.resolution_m = message.info.resolution;
  grid.width = message.info.width;
  grid.height = message.info.height;
  grid.origin_x = p.x;
  grid.origin_y = p.y;
  grid.origin_z = p.z;
  grid.origin_yaw = yaw_from_quaternion({o.x, o.y, o.z, o.w});
  grid.cells.assign(message.data._buffer, message.data._buffer + message.data._length);
  if (auto valid = validate(grid); !valid) return tl::unexpected(valid.error());
  return grid;
}

}  // namespace ravon::drivers::dds
