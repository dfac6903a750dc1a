#pragma once
// Closed-form rigid alignment (Kabsch/Umeyama without scale): the rotation and translation that map
// `from` onto `to` in the weighted least-squares sense, by SVD of the cross-covariance.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

namespace ravon::vo {

// Returns false when the points do not determine a rotation (fewer than 3, collinear, or zero weight).
// `weights` is empty (all ones) or holds one non-negative weight per pair.
bool solve_rigid(std::span<const Eigen::Vector3d> from, std::span<const Eigen::Vector3d> to,
                 std::span<const double> weights, Eigen::Isometry3d& to_from);

}  // namespace ravon::vo
