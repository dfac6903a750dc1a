#pragma once
// The window's factors (DESIGN.md step 8b), as Ceres cost functions on WindowPose blocks (window_pose.hpp)
// and anchored inverse depths.
//
// A landmark is anchored in the keyframe that first saw it in stereo (the anchor): its normalised image
// coordinates there and its inverse depth, (x/z, y/z, 1/z). Stereo gives every landmark a depth at once, so
// 3D points would be as well initialised; anchored inverse depth is chosen because its error is close to
// Gaussian for the far points, whose disparity is a few pixels, where a point's depth error is not, and
// because the anchor's own observation is then linear in it.
//
// - StereoReprojection: the landmark seen in stereo from another window frame: left (u, v) and right u.
// - AnchorReprojection: the same in the anchor itself, where only the landmark is free.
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

class StereoReprojectionFactor final : public ceres::SizedCostFunction<3, 7, 7, 3> {
 public:
  StereoReprojectionFactor() = default;
  void set(const WindowCamera& camera, const StereoObservation& seen);
  // parameters: the anchor pose, the observing frame's pose, the landmark (x/z, y/z, 1/z in the anchor).
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  WindowCamera camera_;
  StereoObservation seen_;
};

class AnchorReprojectionFactor final : public ceres::SizedCostFunction<3, 3> {
 public:
  AnchorReprojectionFactor() = default;
  void set(const WindowCamera& camera, const StereoObservation& seen);
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  WindowCamera camera_;
  StereoObservation seen_;
};

// The landmark that an anchor's stereo observation gives; its inverse depth is not positive where the
// observation's disparity is not.
Eigen::Vector3d anchored_landmark(const WindowCamera& camera, const StereoObservation& seen);

class WheelOdometryFactor final : public ceres::SizedCostFunction<6, 7, 7> {
 public:
  WheelOdometryFactor() = default;
  // `vehicle_delta`: the vehicle at the later frame seen from the vehicle at the earlier one; `covariance`:
  // of a right perturbation of it in (x, y, z, roll, pitch, yaw); `weight` scales its information. The
  // extrinsics are each frame's own (they differ on a moving head).
  void set(const Eigen::Isometry3d& earlier_vehicle_from_camera,
           const Eigen::Isometry3d& later_vehicle_from_camera, const Eigen::Isometry3d& vehicle_delta,
           const Matrix6d& covariance, double weight);
  // parameters: the earlier frame's pose, the later frame's.
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override;

 private:
  template <typename T>
  void residual(const T* earlier_step, const T* later_step, const double* earlier, const double* later,
                T* out) const;

  Eigen::Isometry3d earlier_vehicle_from_camera_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d later_vehicle_from_camera_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d measured_inverse_ = Eigen::Isometry3d::Identity();
  Matrix6d sqrt_information_ = Matrix6d::Identity();
};

}  // namespace ravon::vo
