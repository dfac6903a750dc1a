#pragma once
// Synthetic scenes for the map's tests: points laid out in odom (z up) and seen from a camera there.
#include <Eigen/Geometry>
#include <vector>

namespace ravon::local_map::testing {

// A camera at `position` looking along odom +x, level: camera x right = -y, y down = -z, z forward = +x.
inline Eigen::Isometry3d camera_looking_along_x(const Eigen::Vector3d& position) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  pose.translation() = position;
  return pose;
}

inline std::vector<Eigen::Vector3f> in_camera(const std::vector<Eigen::Vector3d>& odom_points,
                                              const Eigen::Isometry3d& odom_from_camera) {
  std::vector<Eigen::Vector3f> points;
  for (const Eigen::Vector3d& p : odom_points)
    points.push_back((odom_from_camera.inverse() * p).cast<float>());
  return points;
}

// Ground z = slope * x sampled every `step` over x in [x0, x1], y in [y0, y1].
inline void add_ground(std::vector<Eigen::Vector3d>& points, double x0, double x1, double y0, double y1,
                       double slope = 0, double step = 0.05) {
  for (double x = x0; x <= x1; x += step)
    for (double y = y0; y <= y1; y += step) points.emplace_back(x, y, slope * x);
}

// The faces of a box standing on z = base over [x0, x1] x [y0, y1], `height` tall.
inline void add_box(std::vector<Eigen::Vector3d>& points, double x0, double x1, double y0, double y1,
                    double base, double height, double step = 0.05) {
  for (double z = base; z <= base + height; z += step) {
    for (double x = x0; x <= x1; x += step) {
      points.emplace_back(x, y0, z);
      points.emplace_back(x, y1, z);
    }
    for (double y = y0; y <= y1; y += step) {
      points.emplace_back(x0, y, z);
      points.emplace_back(x1, y, z);
    }
  }
  for (double x = x0; x <= x1; x += step)
    for (double y = y0; y <= y1; y += step) points.emplace_back(x, y, base + height);
}

}  // namespace ravon::local_map::testing
