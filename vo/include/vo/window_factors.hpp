#pragma once
// The window's factors (DESIGN.md step 8b), as Ceres cost functions on WindowPose blocks (window_pose.hpp)
// and anchored inverse depths.
//
// A landmark is its bearing in the keyframe that first saw it in stereo (the anchor), fixed at that
// observation's left pixel, and one free inverse depth. Stereo gives every landmark a depth at once, so
// 3D points would be as well initialised; inverse depth is chosen because it leaves one parameter per
// landmark instead of three (the Schur complement then eliminates scalars) and because its error is close to
// Gaussian for the far points, whose disparity is a few pixels, where a point's depth error is not.
//
// - StereoReprojection: the landmark seen in stereo from another window frame: left (u, v) and right u.
// - AnchorDisparity: the anchor's own right-image u, which is all of the anchor's observation that the
//   bearing leaves free.
// - WheelOdometry: the vehicle's motion between two window frames against the wheels' (vo::MotionPrior's
//   vehicle_delta and vehicle_covariance), through the camera-to-vehicle extrinsics.
// Every residual is whitened: in units of its standard deviation.
#include <ceres/sized_cost_function.h>

#include <Eigen/Geometry>

#include "vo/stereo_geometry.hpp"
#include "vo/window_pose.hpp"

namespace ravon::vo {

// The camera model the stereo factors share: the rectified geometry and the disparity offset of the solve.
struct WindowCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0, focal_baseline = 0;
  double disparity_bias = 0;  // geometry.disparity_shift + the disparity offset
  double inverse_sigma = 2;   // 1 / pixel sigma

  static WindowCamera from(const StereoGeometry& geometry, double disparity_offset, double pixel_sigma_px);
};

class StereoReprojectionFactor final : public ceres::SizedCostFunction<3, 7, 7, 1> {
 public:
  StereoReprojectionFactor() = default;
  // `bearing`: the anchor's normalised image coordinates (x/z, y/z); `seen`: the observation in the frame.
  void set(const WindowCamera& camera, const Eigen::Vector2d& bearing, const StereoObservation& seen);
  // parameters: the anchor pose, the observing frame's pose, the inverse depth.
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  WindowCamera camera_;
  Eigen::Vector2d bearing_ = Eigen::Vector2d::Zero();
  StereoObservation seen_;
};

class AnchorDisparityFactor final : public ceres::SizedCostFunction<1, 1> {
 public:
  AnchorDisparityFactor() = default;
  void set(const WindowCamera& camera, const StereoObservation& anchor);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  WindowCamera camera_;
  double measured_u_right_minus_left_ = 0;
};

class WheelOdometryFactor final : public ceres::SizedCostFunction<6, 7, 7> {
 public:
  WheelOdometryFactor() = default;
  // `vehicle_delta`: the vehicle at the later frame seen from the vehicle at the earlier one; `covariance`:
  // of a right perturbation of it in (x, y, z, roll, pitch, yaw); `weight` scales its information.
  void set(const Eigen::Isometry3d& vehicle_from_camera, const Eigen::Isometry3d& vehicle_delta,
           const Matrix6d& covariance, double weight);
  // parameters: the earlier frame's pose, the later frame's.
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  template <typename T>
  void residual(const T* earlier_step, const T* later_step, const double* earlier, const double* later,
                T* out) const;

  Eigen::Isometry3d vehicle_from_camera_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d measured_inverse_ = Eigen::Isometry3d::Identity();
  Matrix6d sqrt_information_ = Matrix6d::Identity();
};

}  // namespace ravon::vo
