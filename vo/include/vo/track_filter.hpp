#pragma once
// The hook where tracks can be dropped before pose estimation: the odometry-predicted filtering
// (DESIGN.md step 6) implements it. Called only on steps that carry a motion prior.
#include <Eigen/Geometry>
#include <optional>
#include <span>

#include "vo/correspondence.hpp"
#include "vo/frame_report.hpp"
#include "vo/motion_prior.hpp"

namespace ravon::vo {

class TrackFilter {
 public:
  virtual ~TrackFilter() = default;
  // Writes one verdict per correspondence; kWrongFlow drops it before RANSAC.
  virtual void classify(std::span<const Correspondence> correspondences, const MotionPrior& prior,
                        const StereoGeometry& geometry, std::span<TrackClass> verdicts) = 0;
  // False when the last classify() found the prior itself wrong and left the step vision-only.
  virtual bool prior_trusted() const { return true; }
  // After the pose was estimated on the kept tracks (`estimated`, null where too few remained): the motion
  // to use instead, where the filter holds a better one than vision alone, else nullopt.
  virtual std::optional<Eigen::Isometry3d> overrule(const Eigen::Isometry3d* /*estimated*/) const {
    return std::nullopt;
  }
};

}  // namespace ravon::vo
