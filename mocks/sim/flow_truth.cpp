#include "mocks/sim/flow_truth.hpp"

#include <cmath>
#include <string>

namespace ravon::mocks::sim {
namespace {

bool project(const hal::CameraIntrinsics& k, const Eigen::Vector3d& camera_point, Eigen::Vector2d& pixel) {
  if (!(camera_point.z() > 1e-9)) return false;
  pixel = Eigen::Vector2d(k.fx * camera_point.x() / camera_point.z() + k.cx,
                          k.fy * camera_point.y() / camera_point.z() + k.cy);
  return true;
}

}  // namespace

hal::Result<PixelMotion> pixel_motion(const GroundTruthFrame& previous, const GroundTruthFrame& current,
                                      const hal::CameraIntrinsics& pinhole, const Eigen::Vector2d& pixel) {
  const int u = static_cast<int>(std::lround(pixel.x()));
  const int v = static_cast<int>(std::lround(pixel.y()));
  if (previous.depth_m.empty() || u < 0 || v < 0 || u >= previous.depth_m.cols || v >= previous.depth_m.rows)
    return hal::make_error(hal::ErrorCode::kInvalidData, "pixel_motion: pixel (" + std::to_string(pixel.x()) +
                                                             ", " + std::to_string(pixel.y()) +
                                                             ") lies outside the image");
  PixelMotion motion;
  motion.depth_m = previous.depth_m.at<float>(v, u);
  motion.object_id = previous.object_id.at<std::uint8_t>(v, u);
  const Eigen::Vector3d ray((pixel.x() - pinhole.cx) / pinhole.fx, (pixel.y() - pinhole.cy) / pinhole.fy,
                            1.0);
  const Eigen::Isometry3d current_from_previous =
      current.world_from_left.inverse() * previous.world_from_left;

  if (!std::isfinite(motion.depth_m)) {
    // A point at infinity: only the rotation moves it.
    const Eigen::Vector3d direction = current_from_previous.linear() * ray;
    motion.ego_in_front = project(pinhole, direction, motion.ego_position);
    motion.true_position = motion.ego_position;
    motion.true_in_front = motion.ego_in_front;
    return motion;
  }
  const Eigen::Vector3d in_previous = static_cast<double>(motion.depth_m) * ray;
  motion.ego_in_front = project(pinhole, current_from_previous * in_previous, motion.ego_position);
  if (motion.object_id == 0) {
    motion.true_position = motion.ego_position;
    motion.true_in_front = motion.ego_in_front;
    return motion;
  }
  const std::size_t k = motion.object_id - 1u;
  if (k >= previous.disturbers.size() || k >= current.disturbers.size())
    return hal::make_error(
        hal::ErrorCode::kInvalidData,
        "pixel_motion: object id " + std::to_string(motion.object_id) + " has no disturber pose");
  const Eigen::Vector3d world_before = previous.world_from_left * in_previous;
  const Eigen::Vector3d world_after = current.disturbers[k].world_from_object *
                                      (previous.disturbers[k].world_from_object.inverse() * world_before);
  motion.true_in_front =
      project(pinhole, current.world_from_left.inverse() * world_after, motion.true_position);
  return motion;
}

}  // namespace ravon::mocks::sim
