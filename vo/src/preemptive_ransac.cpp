#include "vo/preemptive_ransac.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "vo/rigid_solver.hpp"

namespace ravon::vo {

PreemptiveRansac::PreemptiveRansac(const RansacParams& params, const StereoGeometry& geometry)
    : params_(params), geometry_(geometry), rng_(params.seed) {
  params_.hypotheses = std::max(1, params_.hypotheses);
  hypotheses_.reserve(static_cast<std::size_t>(params_.hypotheses));
}

bool PreemptiveRansac::sample(std::span<const Correspondence> c, Eigen::Isometry3d& motion) {
  std::uniform_int_distribution<std::size_t> pick(0, c.size() - 1);
  std::array<std::size_t, 3> idx{};
  idx[0] = pick(rng_);
  do idx[1] = pick(rng_);
  while (idx[1] == idx[0]);
  do idx[2] = pick(rng_);
  while (idx[2] == idx[0] || idx[2] == idx[1]);
  std::array<Eigen::Vector3d, 3> from, to;
  for (int k = 0; k < 3; ++k) {
    from[static_cast<std::size_t>(k)] = c[idx[static_cast<std::size_t>(k)]].previous_point;
    to[static_cast<std::size_t>(k)] = c[idx[static_cast<std::size_t>(k)]].current_point;
  }
  const double spread = params_.min_sample_spread_baselines * geometry_.baseline;
  const double area2 = (from[1] - from[0]).cross(from[2] - from[0]).squaredNorm();
  if ((from[1] - from[0]).norm() < spread || (from[2] - from[0]).norm() < spread ||
      (from[2] - from[1]).norm() < spread || area2 < spread * spread * spread * spread) {
    return false;
  }
  return solve_rigid(from, to, {}, motion);
}

RansacResult PreemptiveRansac::estimate(std::span<const Correspondence> c, double disparity_offset) {
  RansacResult result;
  if (c.size() < 3) return result;
  hypotheses_.clear();
  const int budget = params_.hypotheses;
  for (int attempt = 0; attempt < 4 * budget && static_cast<int>(hypotheses_.size()) < budget; ++attempt) {
    Eigen::Isometry3d motion;
    if (sample(c, motion)) hypotheses_.push_back({motion, 0.0});
  }
  if (hypotheses_.empty()) return result;
  result.hypotheses_scored = static_cast<int>(hypotheses_.size());

  order_.resize(c.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<std::uint32_t>(i);
  std::shuffle(order_.begin(), order_.end(), rng_);

  // Nister's schedule: after each block of observations keep the better half, until one is left.
  const int halvings = static_cast<int>(std::ceil(std::log2(static_cast<double>(hypotheses_.size()))));
  const std::size_t block = params_.block_size > 0
                                ? static_cast<std::size_t>(params_.block_size)
                                : std::max<std::size_t>(1, c.size() / static_cast<std::size_t>(halvings + 1));
  const double cap = params_.inlier_threshold_px * params_.inlier_threshold_px;
  std::size_t alive = hypotheses_.size();
  std::size_t next = 0;
  while (alive > 1 && next < order_.size()) {
    const std::size_t end = std::min(order_.size(), next + block);
    for (std::size_t h = 0; h < alive; ++h) {
      for (std::size_t k = next; k < end; ++k) {
        hypotheses_[h].score +=
            reprojection_error2(geometry_, c[order_[k]], hypotheses_[h].motion, disparity_offset, cap);
      }
    }
    result.score_evaluations += static_cast<int>(alive * (end - next));
    next = end;
    const std::size_t keep = std::max<std::size_t>(1, alive / 2);
    std::nth_element(hypotheses_.begin(), hypotheses_.begin() + static_cast<std::ptrdiff_t>(keep - 1),
                     hypotheses_.begin() + static_cast<std::ptrdiff_t>(alive),
                     [](const Hypothesis& a, const Hypothesis& b) { return a.score < b.score; });
    alive = keep;
  }
  const auto best =
      std::min_element(hypotheses_.begin(), hypotheses_.begin() + static_cast<std::ptrdiff_t>(alive),
                       [](const Hypothesis& a, const Hypothesis& b) { return a.score < b.score; });
  result.found = true;
  result.motion = best->motion;
  return result;
}

int PreemptiveRansac::classify(std::span<const Correspondence> c, const Eigen::Isometry3d& motion,
                               double disparity_offset, std::vector<std::uint8_t>& inlier) const {
  const double threshold2 = params_.inlier_threshold_px * params_.inlier_threshold_px;
  inlier.resize(c.size());
  int count = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const bool in =
        reprojection_error2(geometry_, c[i], motion, disparity_offset, 2 * threshold2) <= threshold2;
    inlier[i] = static_cast<std::uint8_t>(in);
    count += in ? 1 : 0;
  }
  return count;
}

}  // namespace ravon::vo
