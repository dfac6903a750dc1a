#include "vo/rigid_solver.hpp"

#include <Eigen/SVD>
#include <cmath>

namespace ravon::vo {

bool solve_rigid(std::span<const Eigen::Vector3d> from, std::span<const Eigen::Vector3d> to,
                 std::span<const double> weights, Eigen::Isometry3d& to_from) {
  const std::size_t n = from.size();
  if (n < 3 || to.size() != n || (!weights.empty() && weights.size() != n)) return false;
  auto weight = [&](std::size_t i) { return weights.empty() ? 1.0 : weights[i]; };
  double total = 0;
  Eigen::Vector3d mean_from = Eigen::Vector3d::Zero(), mean_to = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    total += weight(i);
    mean_from += weight(i) * from[i];
    mean_to += weight(i) * to[i];
  }
  if (!(total > 0)) return false;
  mean_from /= total;
  mean_to /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
    covariance += weight(i) * (to[i] - mean_to) * (from[i] - mean_from).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  if (!(s(1) > 1e-12 * std::max(1.0, s(0)))) return false;  // collinear: rotation about the line is free
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) fix(2, 2) = -1;
  const Eigen::Matrix3d rotation = svd.matrixU() * fix * svd.matrixV().transpose();
  if (!rotation.allFinite()) return false;
  to_from.setIdentity();
  to_from.linear() = rotation;
  to_from.translation() = mean_to - rotation * mean_from;
  return true;
}

}  // namespace ravon::vo
