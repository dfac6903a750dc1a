#pragma once
// Preemptive RANSAC (Nister 2003): a fixed budget of 3-point hypotheses, each solved in closed form,
// scored block by block on the truncated reprojection error; the worse half is dropped after each
// block. The generator is seeded, so a run repeats exactly.
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "vo/correspondence.hpp"
#include "vo/params.hpp"

namespace ravon::vo {

struct RansacResult {
  bool found = false;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();  // maps reference points into the current frame
  int hypotheses_scored = 0;
  int score_evaluations = 0;  // hypothesis x observation scores computed
};

class PreemptiveRansac {
 public:
  PreemptiveRansac(const RansacParams& params, const StereoGeometry& geometry);

  RansacResult estimate(std::span<const Correspondence> correspondences, double disparity_offset);

  // Marks the correspondences whose reprojection error under `motion` is within the inlier threshold.
  int classify(std::span<const Correspondence> correspondences, const Eigen::Isometry3d& motion,
               double disparity_offset, std::vector<std::uint8_t>& inlier) const;

 private:
  struct Hypothesis {
    Eigen::Isometry3d motion;
    double score;
  };
  bool sample(std::span<const Correspondence> c, Eigen::Isometry3d& motion);

  RansacParams params_;
  StereoGeometry geometry_;
  std::mt19937_64 rng_;
  std::vector<Hypothesis> hypotheses_;
  std::vector<std::uint32_t> order_;
};

}  // namespace ravon::vo
