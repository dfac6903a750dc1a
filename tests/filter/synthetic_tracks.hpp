#pragma once
// Synthetic stereo correspondences of a static scene seen by a moving rectified stereo camera, for the
// filter tests: exact observations (plus optional noise) of points moved by a known camera motion.
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "vo/correspondence.hpp"
#include "vo/stereo_geometry.hpp"

namespace ravon::vo::testing {

inline StereoGeometry test_geometry() {
  StereoGeometry g;
  g.fx = g.fy = 500;
  g.cx = 319.5;
  g.cy = 239.5;
  g.baseline = 0.3;
  g.width = 640;
  g.height = 480;
  return g;
}

// The vehicle frame (x forward, y left, z up) from the camera frame (x right, y down, z forward), the camera
// 1.5 m up and 0.5 m ahead.
inline Eigen::Isometry3d test_vehicle_from_camera() {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  m.translation() = Eigen::Vector3d(0.5, 0, 1.5);
  return m;
}

inline Correspondence observe(const StereoGeometry& g, const Eigen::Vector3d& point,
                              const Eigen::Isometry3d& motion, std::uint32_t track) {
  Correspondence c;
  c.previous = g.project(point, 0);
  c.current = g.project(motion * point, 0);
  c.previous_point = g.triangulate(c.previous, 0);
  c.current_point = g.triangulate(c.current, 0);
  c.track = track;
  return c;
}

// `count` points spread over the image at 4-40 m depth.
inline std::vector<Correspondence> static_scene(const StereoGeometry& g, const Eigen::Isometry3d& motion,
                                                int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(20, g.width - 20), v(20, g.height - 20), z(4, 40);
  std::vector<Correspondence> out;
  while (static_cast<int>(out.size()) < count) {
    // One draw per statement: the order of evaluation of function arguments is unspecified (gcc and
    // clang differ), and the data must not depend on the compiler.
    const double depth = z(rng);
    const double pv = v(rng);
    const double pu = u(rng);
    const Eigen::Vector3d p((pu - g.cx) * depth / g.fx, (pv - g.cy) * depth / g.fy, depth);
    const Eigen::Vector3d q = motion * p;
    if (q.z() < 1) continue;
    const StereoObservation o = g.project(q, 0);
    if (o.u_left < 0 || o.u_left >= g.width || o.v < 0 || o.v >= g.height) continue;
    out.push_back(observe(g, p, motion, static_cast<std::uint32_t>(out.size())));
  }
  return out;
}

inline Eigen::Isometry3d forward_in_camera(double metres) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.translation() = Eigen::Vector3d(0, 0, -metres);  // points come closer as the camera drives forward
  return m;
}

}  // namespace ravon::vo::testing
