#pragma once
// Where a landmark seen at t-1 must reappear at t (DESIGN.md step 6): moved by the prior's camera delta
// and projected into the left and right images, with the pixel covariance that the prior's covariance
// and the landmark's depth uncertainty give.
#include <Eigen/Core>

#include "vo/motion_prior.hpp"
#include "vo/stereo_geometry.hpp"

namespace ravon::vo {

struct FlowPrediction {
  bool valid = false;  // false: the moved point is behind the camera at t
  StereoObservation observation;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (u_left, v, u_right), px^2
};

// `point` is in the camera frame at t-1; `depth_sigma_m` its depth's standard deviation along the ray.
// The covariance holds the prior's part and the depth's part, no measurement noise.
FlowPrediction predict_flow(const StereoGeometry& geometry, const Eigen::Isometry3d& motion,
                            const Eigen::Matrix<double, 6, 6>& motion_covariance,
                            const Eigen::Vector3d& point, double depth_sigma_m, double disparity_offset = 0);

// The depth standard deviation of a stereo point with the given disparity noise.
double stereo_depth_sigma(const StereoGeometry& geometry, double depth_m, double disparity_sigma_px);

}  // namespace ravon::vo
