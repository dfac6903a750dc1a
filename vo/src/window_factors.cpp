#include "vo/window_factors.hpp"

#include <ceres/jet.h>
#include <ceres/rotation.h>

#include "vo/skew.hpp"

namespace ravon::vo {
namespace {

using RowJacobian3x7 = Eigen::Matrix<double, 3, 7, Eigen::RowMajor>;

Eigen::Matrix3d rotation_of(const double* pose) {
  return Eigen::Quaterniond(pose[6], pose[3], pose[4], pose[5]).normalized().toRotationMatrix();
}

template <typename T>
Eigen::Matrix<T, 3, 3> moved_rotation(const T* step, const double* pose) {
  Eigen::Matrix<T, 3, 3> exp;
  ceres::AngleAxisToRotationMatrix(step + 3, ceres::ColumnMajorAdapter3x3(exp.data()));
  return exp * rotation_of(pose).cast<T>();
}

template <typename T>
Eigen::Matrix<T, 3, 1> moved_translation(const T* step, const double* pose) {
  return Eigen::Matrix<T, 3, 1>(T(pose[0]) + step[0], T(pose[1]) + step[1], T(pose[2]) + step[2]);
}

}  // namespace

WindowCamera WindowCamera::from(const StereoGeometry& geometry, double disparity_offset,
                                double pixel_sigma_px) {
  WindowCamera c;
  c.fx = geometry.fx;
  c.fy = geometry.fy;
  c.cx = geometry.cx;
  c.cy = geometry.cy;
  c.focal_baseline = geometry.focal_baseline();
  c.disparity_bias = geometry.disparity_shift + disparity_offset;
  c.inverse_sigma = 1.0 / pixel_sigma_px;
  return c;
}

void StereoReprojectionFactor::set(const WindowCamera& camera, const StereoObservation& seen) {
  camera_ = camera;
  seen_ = seen;
}

bool StereoReprojectionFactor::Evaluate(double const* const* parameters, double* residuals,
                                        double** jacobians) const {
  const double* anchor = parameters[0];
  const double* frame = parameters[1];
  const double* landmark = parameters[2];
  const double inverse_depth = landmark[2];
  if (!(inverse_depth > 0)) return false;
  const Eigen::Matrix3d anchor_rotation = rotation_of(anchor), frame_rotation = rotation_of(frame);
  const Eigen::Vector3d anchor_point = Eigen::Vector3d(landmark[0], landmark[1], 1.0) / inverse_depth;
  const Eigen::Vector3d rotated = anchor_rotation * anchor_point;  // world-aligned, from the anchor
  const Eigen::Vector3d from_frame =
      rotated + Eigen::Vector3d(anchor[0] - frame[0], anchor[1] - frame[1], anchor[2] - frame[2]);
  const Eigen::Vector3d p = frame_rotation.transpose() * from_frame;
  if (!(p.z() > 1e-6)) return false;
  const double inv_z = 1.0 / p.z();
  const double u = camera_.fx * p.x() * inv_z + camera_.cx;
  const double v = camera_.fy * p.y() * inv_z + camera_.cy;
  const double u_right = u - camera_.focal_baseline * inv_z + camera_.disparity_bias;
  const double s = camera_.inverse_sigma;
  residuals[0] = (u - seen_.u_left) * s;
  residuals[1] = (v - seen_.v) * s;
  residuals[2] = (u_right - seen_.u_right) * s;
  if (jacobians == nullptr) return true;

  Eigen::Matrix3d d_projection;
  d_projection << camera_.fx * inv_z, 0, -camera_.fx * p.x() * inv_z * inv_z,  //
      0, camera_.fy * inv_z, -camera_.fy * p.y() * inv_z * inv_z,              //
      camera_.fx * inv_z, 0, (camera_.focal_baseline - camera_.fx * p.x()) * inv_z * inv_z;
  d_projection *= s;
  const Eigen::Matrix3d d_world = d_projection * frame_rotation.transpose();  // d residual / d world point
  if (jacobians[0] != nullptr) {
    Eigen::Map<RowJacobian3x7> j(jacobians[0]);
    j.leftCols<3>() = d_world;
    j.block<3, 3>(0, 3) = -d_world * skew(rotated);
    j.col(6).setZero();
  }
  if (jacobians[1] != nullptr) {
    Eigen::Map<RowJacobian3x7> j(jacobians[1]);
    j.leftCols<3>() = -d_world;
    j.block<3, 3>(0, 3) = d_world * skew(from_frame);
    j.col(6).setZero();
  }
  if (jacobians[2] != nullptr) {
    // d anchor point / d (x/z, y/z, 1/z)
    Eigen::Matrix3d d_landmark;
    d_landmark.col(0) = Eigen::Vector3d(1.0 / inverse_depth, 0, 0);
    d_landmark.col(1) = Eigen::Vector3d(0, 1.0 / inverse_depth, 0);
    d_landmark.col(2) = -anchor_point / inverse_depth;
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> j(jacobians[2]);
    j = d_world * anchor_rotation * d_landmark;
  }
  return true;
}

void AnchorReprojectionFactor::set(const WindowCamera& camera, const StereoObservation& seen) {
  camera_ = camera;
  seen_ = seen;
}

bool AnchorReprojectionFactor::Evaluate(double const* const* parameters, double* residuals,
                                        double** jacobians) const {
  const double* landmark = parameters[0];
  const double s = camera_.inverse_sigma;
  const double u = camera_.fx * landmark[0] + camera_.cx;
  residuals[0] = (u - seen_.u_left) * s;
  residuals[1] = (camera_.fy * landmark[1] + camera_.cy - seen_.v) * s;
  residuals[2] = (u - camera_.focal_baseline * landmark[2] + camera_.disparity_bias - seen_.u_right) * s;
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> j(jacobians[0]);
    j << camera_.fx * s, 0, 0, 0, camera_.fy * s, 0, camera_.fx * s, 0, -camera_.focal_baseline * s;
  }
  return true;
}

Eigen::Vector3d anchored_landmark(const WindowCamera& camera, const StereoObservation& seen) {
  return {(seen.u_left - camera.cx) / camera.fx, (seen.v - camera.cy) / camera.fy,
          (seen.u_left - seen.u_right + camera.disparity_bias) / camera.focal_baseline};
}

void WheelOdometryFactor::set(const Eigen::Isometry3d& earlier_vehicle_from_camera,
                              const Eigen::Isometry3d& later_vehicle_from_camera,
                              const Eigen::Isometry3d& vehicle_delta, const Matrix6d& covariance,
                              double weight) {
  earlier_vehicle_from_camera_ = earlier_vehicle_from_camera;
  later_vehicle_from_camera_ = later_vehicle_from_camera;
  measured_inverse_ = vehicle_delta.inverse();
  const Matrix6d information = weight * covariance.inverse();
  sqrt_information_ = information.llt().matrixU();
}

template <typename T>
void WheelOdometryFactor::residual(const T* earlier_step, const T* later_step, const double* earlier,
                                   const double* later, T* out) const {
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  const Matrix3 r_i = moved_rotation(earlier_step, earlier), r_j = moved_rotation(later_step, later);
  const Vector3 t_i = moved_translation(earlier_step, earlier), t_j = moved_translation(later_step, later);
  // The later camera in the earlier camera's frame, then the same motion of the vehicle.
  const Matrix3 r_camera = r_i.transpose() * r_j;
  const Vector3 t_camera = r_i.transpose() * (t_j - t_i);
  const Matrix3 r_vi = earlier_vehicle_from_camera_.linear().cast<T>();
  const Vector3 t_vi = earlier_vehicle_from_camera_.translation().cast<T>();
  const Matrix3 r_vj = later_vehicle_from_camera_.linear().cast<T>();
  const Vector3 t_vj = later_vehicle_from_camera_.translation().cast<T>();
  const Matrix3 r_vehicle = r_vi * r_camera * r_vj.transpose();
  const Vector3 t_vehicle = r_vi * t_camera + t_vi - r_vehicle * t_vj;
  // The error as a right perturbation of the measurement.
  const Matrix3 r_error = measured_inverse_.linear().cast<T>() * r_vehicle;
  const Vector3 t_error =
      measured_inverse_.linear().cast<T>() * t_vehicle + measured_inverse_.translation().cast<T>();
  Eigen::Matrix<T, 6, 1> error;
  error.template head<3>() = t_error;
  T angle_axis[3];
  ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(r_error.data()), angle_axis);
  error.template tail<3>() = Vector3(angle_axis[0], angle_axis[1], angle_axis[2]);
  Eigen::Map<Eigen::Matrix<T, 6, 1>> whitened(out);
  whitened = sqrt_information_.cast<T>() * error;
}

bool WheelOdometryFactor::Evaluate(double const* const* parameters, double* residuals,
                                   double** jacobians) const {
  if (jacobians == nullptr) {
    const double zero[6] = {0, 0, 0, 0, 0, 0};
    residual(zero, zero, parameters[0], parameters[1], residuals);
    return true;
  }
  using Jet = ceres::Jet<double, 12>;
  Jet earlier_step[6], later_step[6], out[6];
  for (int k = 0; k < 6; ++k) {
    earlier_step[k] = Jet(0.0, k);
    later_step[k] = Jet(0.0, 6 + k);
  }
  residual(earlier_step, later_step, parameters[0], parameters[1], out);
  for (int r = 0; r < 6; ++r) {
    residuals[r] = out[r].a;
    for (int b = 0; b < 2; ++b) {
      if (jacobians[b] == nullptr) continue;
      for (int c = 0; c < 6; ++c) jacobians[b][r * 7 + c] = out[r].v[6 * b + c];
      jacobians[b][r * 7 + 6] = 0;
    }
  }
  return true;
}

}  // namespace ravon::vo
