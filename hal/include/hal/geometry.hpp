#pragma once
// Plain geometric values shared between layers. No linear-algebra library here: layers that compute
// convert to Eigen or OpenCV at their own edge.
#include <array>
#include <cstdint>

namespace ravon::hal {

// A rigid transform: p_to = rotation * p_from + translation. Rotation is row-major 3x3.
struct RigidTransform {
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 3> translation{0, 0, 0};
};

struct StampedPose {
  std::int64_t t_ns = 0;  // the time the pose holds at
  RigidTransform pose;    // world_from_body
};

// A planar pose (x forward, y left, yaw counter-clockwise), as wheel odometry gives it.
struct Pose2 {
  double x = 0;
  double y = 0;
  double yaw = 0;
};

}  // namespace ravon::hal
