#pragma once
// One landmark seen in stereo at the reference time (t-1) and again at t.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "vo/stereo_geometry.hpp"

namespace ravon::vo {

struct Correspondence {
  StereoObservation previous;
  StereoObservation current;
  Eigen::Vector3d previous_point = Eigen::Vector3d::Zero();  // triangulated from `previous`
  Eigen::Vector3d current_point = Eigen::Vector3d::Zero();   // triangulated from `current`
  double weight = 1;        // inverse depth variance, for the closed-form alignment
  std::uint32_t track = 0;  // index into the frame report's tracks
};

// Squared reprojection error (px^2) of `c.previous_point` moved by `motion` against `c.current`,
// summed over the left (u, v) and right (u) image; a point that lands behind the camera gets `cap`.
double reprojection_error2(const StereoGeometry& geometry, const Correspondence& c,
                           const Eigen::Isometry3d& motion, double disparity_offset, double cap);

}  // namespace ravon::vo
