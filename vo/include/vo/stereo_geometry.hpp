#pragma once
// The rectified stereo camera that triangulation and reprojection work in. Both rectified cameras share
// fx, fy, cx, cy; the right one sits `baseline` metres along +x. `disparity_offset` models a constant
// bias of the measured disparity (true = measured + offset), as an imperfect calibration leaves it.
#include <Eigen/Core>

namespace ravon::vo {

struct StereoObservation {
  double u_left = 0;
  double v = 0;
  double u_right = 0;
};

struct StereoGeometry {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double baseline = 0;  // metres
  int width = 0;
  int height = 0;
  // cx_right - cx_left for pre-rectified input whose principal points differ; 0 after our own rectification.
  double disparity_shift = 0;

  double focal_baseline() const { return fx * baseline; }

  Eigen::Vector3d triangulate(const StereoObservation& obs, double disparity_offset) const {
    const double depth = focal_baseline() / (obs.u_left - obs.u_right + disparity_shift + disparity_offset);
    return {(obs.u_left - cx) * depth / fx, (obs.v - cy) * depth / fy, depth};
  }

  // The observation that a point in the left camera frame gives, with the same disparity bias.
  StereoObservation project(const Eigen::Vector3d& p, double disparity_offset) const {
    const double inv_z = 1.0 / p.z();
    const double u = fx * p.x() * inv_z + cx;
    return {u, fy * p.y() * inv_z + cy, u - focal_baseline() * inv_z + disparity_shift + disparity_offset};
  }
};

}  // namespace ravon::vo
