#pragma once
// Refines a motion on its inliers: a weighted closed-form alignment first, then Gauss-Newton on the
// reprojection error in both directions (reference points into the current images and current points
// into the reference images) with a Huber loss. It can also estimate the stereo disparity offset as a
// seventh parameter and report how well the frame determines it.
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "vo/correspondence.hpp"
#include "vo/params.hpp"

namespace ravon::vo {

struct RefineResult {
  bool ok = false;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  double disparity_offset = 0;
  double offset_information = 0;  // the marginal information (1/px^2) this frame holds on the offset
  double rms_px = 0;              // per-coordinate RMS of the forward reprojection residuals
};

class PoseRefiner {
 public:
  PoseRefiner(const RefineParams& params, const StereoGeometry& geometry);

  RefineResult refine(std::span<const Correspondence> correspondences, std::span<const std::uint8_t> inlier,
                      const Eigen::Isometry3d& initial, double disparity_offset, bool estimate_offset);

 private:
  RefineParams params_;
  StereoGeometry geometry_;
  std::vector<Eigen::Vector3d> from_, to_;
  std::vector<double> weights_;
};

}  // namespace ravon::vo
