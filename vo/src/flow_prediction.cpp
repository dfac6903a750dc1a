#include "vo/flow_prediction.hpp"

namespace ravon::vo {

FlowPrediction predict_flow(const StereoGeometry& geometry, const Eigen::Isometry3d& motion,
                            const Eigen::Matrix<double, 6, 6>& motion_covariance,
                            const Eigen::Vector3d& point, double depth_sigma_m, double disparity_offset) {
  FlowPrediction prediction;
  const Eigen::Vector3d q = motion * point;
  if (q.z() <= 1e-6 || point.z() <= 1e-6) return prediction;
  prediction.valid = true;
  prediction.observation = geometry.project(q, disparity_offset);

  const double inv_z = 1.0 / q.z();
  const double fb = geometry.focal_baseline();
  Eigen::Matrix3d projection;                                                  // d(u_left, v, u_right) / dq
  projection << geometry.fx * inv_z, 0, -geometry.fx * q.x() * inv_z * inv_z,  //
      0, geometry.fy * inv_z, -geometry.fy * q.y() * inv_z * inv_z,            //
      geometry.fx * inv_z, 0, -geometry.fx * q.x() * inv_z * inv_z + fb * inv_z * inv_z;

  Eigen::Matrix<double, 3, 6> by_motion;  // a left perturbation: q + rho + phi x q
  by_motion.leftCols<3>().setIdentity();
  by_motion.rightCols<3>() << 0, q.z(), -q.y(), -q.z(), 0, q.x(), q.y(), -q.x(), 0;
  const Eigen::Matrix<double, 3, 6> a = projection * by_motion;
  const Eigen::Vector3d along_ray = projection * (motion.linear() * (point / point.z())) * depth_sigma_m;
  prediction.covariance = a * motion_covariance * a.transpose() + along_ray * along_ray.transpose();
  return prediction;
}

double stereo_depth_sigma(const StereoGeometry& geometry, double depth_m, double disparity_sigma_px) {
  return depth_m * depth_m * disparity_sigma_px / geometry.focal_baseline();
}

}  // namespace ravon::vo
