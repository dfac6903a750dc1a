#include "vo/odometry_gate.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "vo/flow_prediction.hpp"
#include "vo/rigid_solver.hpp"
#include "vo/small_motion.hpp"

namespace ravon::vo {
namespace {

RansacParams consensus_params(const OdometryParams& odometry, const GateParams& gate) {
  RansacParams p = odometry.ransac;
  p.inlier_threshold_px = gate.distrust_inlier_px;
  return p;
}

}  // namespace

OdometryGate::OdometryGate(const GateParams& gate, const OdometryParams& odometry,
                           const StereoGeometry& geometry)
    : params_(gate),
      ransac_(consensus_params(odometry, gate), geometry),
      refiner_(odometry.refine, geometry),
      rng_(gate.seed) {
  const std::size_t capacity =
      static_cast<std::size_t>(odometry.detector.bucket_cols * odometry.detector.bucket_rows *
                               odometry.detector.features_per_bucket) *
      2;
  flags_.reserve(capacity);
  candidates_.reserve(capacity);
  ranked_.reserve(capacity);
  scratch_.reserve(capacity);
  residuals_.reserve(capacity);
  cells_.reserve(static_cast<std::size_t>(gate.distrust_grid * gate.distrust_grid));
}

int OdometryGate::gate(std::span<const Correspondence> correspondences, const Eigen::Isometry3d& motion,
                       const Eigen::Matrix<double, 6, 6>& covariance, const StereoGeometry& geometry,
                       std::span<TrackClass> verdicts) const {
  const double k2 = params_.gate_sigmas * params_.gate_sigmas;
  const double min2 = params_.min_gate_px * params_.min_gate_px;
  // Tracked at t and matched at t-1 and t: two measurements per coordinate, four per disparity.
  const double tracking2 = tracking_sigma_px_ * tracking_sigma_px_;
  int consistent = 0;
  for (std::size_t k = 0; k < correspondences.size(); ++k) {
    const Correspondence& c = correspondences[k];
    const double depth_sigma = stereo_depth_sigma(geometry, c.previous_point.z(), params_.disparity_sigma_px);
    const FlowPrediction p = predict_flow(geometry, motion, covariance, c.previous_point, depth_sigma);
    if (!p.valid) {
      if (!verdicts.empty()) verdicts[k] = TrackClass::kWrongFlow;
      continue;
    }
    // The larger eigenvalue of the left image's 2x2 covariance.
    const double a = p.covariance(0, 0), b = p.covariance(0, 1), c2 = p.covariance(1, 1);
    const double image_var = 0.5 * (a + c2) + std::sqrt(0.25 * (a - c2) * (a - c2) + b * b) + 2 * tracking2;
    const Eigen::Vector3d d(1, 0, -1);
    const double disparity_var = d.dot(p.covariance * d) + 4 * tracking2;
    const double du = c.current.u_left - p.observation.u_left;
    const double dv = c.current.v - p.observation.v;
    const double dd = (c.current.u_left - c.current.u_right) - (p.observation.u_left - p.observation.u_right);
    const bool image_ok = du * du + dv * dv <= min2 + k2 * image_var;
    const bool disparity_ok = dd * dd <= min2 + k2 * disparity_var;
    if (!verdicts.empty())
      verdicts[k] = image_ok && disparity_ok ? TrackClass::kConsistent : TrackClass::kWrongFlow;
    if (image_ok && disparity_ok) ++consistent;
  }
  return consistent;
}

void OdometryGate::measure_tracking_noise(std::span<const Correspondence> correspondences,
                                          const Eigen::Isometry3d& motion, const StereoGeometry& geometry,
                                          std::span<const TrackClass> verdicts) {
  residuals_.clear();
  for (std::size_t k = 0; k < correspondences.size(); ++k) {
    if (verdicts[k] != TrackClass::kConsistent) continue;
    const StereoObservation p = geometry.project(motion * correspondences[k].previous_point, 0);
    residuals_.push_back(
        std::hypot(correspondences[k].current.u_left - p.u_left, correspondences[k].current.v - p.v));
  }
  if (residuals_.empty()) return;
  const auto mid = residuals_.begin() + static_cast<std::ptrdiff_t>(residuals_.size() / 2);
  std::nth_element(residuals_.begin(), mid, residuals_.end());
  // The median of a 2D Gaussian residual's norm is 1.177 sigma; the residual holds two measurements.
  tracking_sigma_px_ = std::max(params_.min_tracking_sigma_px, *mid / (1.1774 * std::sqrt(2.0)));
}

double OdometryGate::mahalanobis2(const Eigen::Isometry3d& motion, const MotionPrior& prior) const {
  const Eigen::Matrix<double, 6, 1> xi = log_small(motion * prior.camera_delta.inverse());
  return xi.dot(prior.covariance.ldlt().solve(xi));
}

double OdometryGate::beyond_wheels_mahalanobis2(const Eigen::Isometry3d& motion,
                                                const MotionPrior& prior) const {
  const Eigen::Matrix<double, 6, 2>& wheels = prior.wheel_directions;
  if (wheels.isZero()) return 0;
  const Eigen::Matrix<double, 6, 1> xi = log_small(motion * prior.camera_delta.inverse());
  const auto information = prior.covariance.ldlt();
  // Generalised least squares: the wheel errors that bring the motion closest to the prior.
  const Eigen::Matrix<double, 6, 2> weighted = information.solve(wheels);
  const Eigen::Vector2d error = (wheels.transpose() * weighted).ldlt().solve(weighted.transpose() * xi);
  const Eigen::Matrix<double, 6, 1> rest = xi - wheels * error;
  return rest.dot(information.solve(rest));
}

bool OdometryGate::wheels_can_explain(std::span<const Correspondence> correspondences,
                                      const Eigen::Isometry3d& consensus, const MotionPrior& prior) {
  // A 3-track motion carries its sample's noise; judge the consensus by the motion its support gives.
  const RefineResult refined = refiner_.refine(correspondences, flags_, consensus, 0, false);
  const Eigen::Isometry3d motion =
      refined.ok && refined.motion.matrix().allFinite() ? refined.motion : consensus;
  return beyond_wheels_mahalanobis2(motion, prior) <= params_.max_beyond_wheels_mahalanobis2;
}

int OdometryGate::enough_hypotheses(int support, std::size_t candidates) const {
  // As in adaptive RANSAC: enough draws that one sample of three tracks from the best support found so far
  // came up with the given confidence, between the budget and its ceiling.
  const double share = std::clamp(static_cast<double>(std::max(support, params_.min_refine_tracks)) /
                                      static_cast<double>(std::max<std::size_t>(candidates, 1)),
                                  1e-3, 1.0);
  const double miss = 1.0 - share * share * share;
  const double needed = miss <= 0 ? 0 : std::log(1.0 - params_.hypothesis_confidence) / std::log(miss);
  const int wanted = static_cast<int>(std::min<double>(params_.max_hypotheses, std::ceil(needed)));
  return std::max(params_.hypotheses, wanted);
}

Eigen::Isometry3d OdometryGate::best_compatible_hypothesis(std::span<const Correspondence> correspondences,
                                                           std::span<const TrackClass> verdicts,
                                                           const MotionPrior& prior,
                                                           const StereoGeometry& geometry) {
  const double threshold2 = params_.hypothesis_inlier_px * params_.hypothesis_inlier_px;
  // Samples are drawn first among the tracks nearest the odometry's prediction, then from ever more of
  // them (as PROSAC does): at high disturber coverage a uniform draw rarely picks three static tracks.
  ranked_.clear();
  for (std::size_t k = 0; k < correspondences.size(); ++k) {
    if (verdicts[k] != TrackClass::kConsistent) continue;
    ranked_.push_back({reprojection_error2(geometry, correspondences[k], prior.camera_delta, 0,
                                           std::numeric_limits<double>::max()),
                       static_cast<std::uint32_t>(k)});
  }
  std::sort(ranked_.begin(), ranked_.end());
  candidates_.clear();
  for (const auto& [error2, k] : ranked_) candidates_.push_back(k);
  const auto fits = [&](std::uint32_t k, const Eigen::Isometry3d& motion) {
    return reprojection_error2(geometry, correspondences[k], motion, 0, 4 * threshold2) <= threshold2;
  };
  // The coarse gate can hold the static world and disturbers that move slowly enough to fit the odometry's
  // slack, each a rigid motion of its own. Peel them off one by one, each the best supported compatible
  // motion among the tracks left, and take as the ego motion the one most probable under the prior:
  // log(support) - m2 / 2 (a mixture whose weights are the supports, the prior's density on the motion).
  Eigen::Isometry3d best = prior.camera_delta;
  double best_score = -std::numeric_limits<double>::infinity();
  flags_.assign(correspondences.size(), 0);
  for (int cluster = 0; cluster < params_.max_clusters; ++cluster) {
    if (candidates_.size() < static_cast<std::size_t>(std::max(3, params_.min_refine_tracks))) break;
    Eigen::Isometry3d top = prior.camera_delta;
    int top_support = 0;
    // The first samples come from the smallest set that could confirm a motion.
    const std::size_t first_pool =
        std::min(candidates_.size(), static_cast<std::size_t>(params_.min_refine_tracks));
    int budget = enough_hypotheses(top_support, candidates_.size());
    for (int h = 0; h < budget; ++h) {
      const std::size_t growth = static_cast<std::size_t>(std::min(h + 1, params_.hypotheses));
      const std::size_t pool =
          std::max(first_pool, candidates_.size() * growth / static_cast<std::size_t>(params_.hypotheses));
      std::uniform_int_distribution<std::size_t> pick(0, pool - 1);
      std::array<Eigen::Vector3d, 3> from, to;
      for (int j = 0; j < 3; ++j) {
        const Correspondence& c = correspondences[candidates_[pick(rng_)]];
        from[static_cast<std::size_t>(j)] = c.previous_point;
        to[static_cast<std::size_t>(j)] = c.current_point;
      }
      Eigen::Isometry3d motion;
      if (!solve_rigid(from, to, {}, motion)) continue;
      if (mahalanobis2(motion, prior) > params_.max_refine_mahalanobis2) continue;
      int n = 0;
      for (const std::uint32_t k : candidates_) n += fits(k, motion) ? 1 : 0;
      if (n > top_support) {
        top_support = n;
        budget = enough_hypotheses(top_support, candidates_.size());
        top = motion;
      }
    }
    if (top_support < params_.min_refine_tracks) break;
    std::fill(flags_.begin(), flags_.end(), 0);
    for (const std::uint32_t k : candidates_) flags_[k] = fits(k, top) ? 1 : 0;
    // A 3-point motion carries its sample's noise; judge the cluster by the motion its support gives.
    const RefineResult refined = refiner_.refine(correspondences, flags_, top, 0, false);
    const Eigen::Isometry3d motion = refined.ok && refined.motion.matrix().allFinite() ? refined.motion : top;
    const double score = std::log(static_cast<double>(top_support)) - 0.5 * mahalanobis2(motion, prior);
    if (score > best_score) {
      best_score = score;
      best = motion;
    }
    std::erase_if(candidates_, [&](std::uint32_t k) { return flags_[k] != 0; });
  }
  return best;
}

bool OdometryGate::consensus_outweighs_prior(std::span<const Correspondence> correspondences,
                                             const MotionPrior& prior, const StereoGeometry& geometry) {
  // Far points fit both motions and say nothing; count only the tracks that fit one of them.
  scratch_.resize(correspondences.size());
  gate(correspondences, prior.camera_delta, Eigen::Matrix<double, 6, 6>::Zero(), geometry, scratch_);
  int consensus_only = 0, prior_only = 0;
  for (std::size_t k = 0; k < correspondences.size(); ++k) {
    const bool fits_prior = scratch_[k] == TrackClass::kConsistent;
    if (flags_[k] && !fits_prior) ++consensus_only;
    if (!flags_[k] && fits_prior) ++prior_only;
  }
  return consensus_only >= params_.distrust_min_consensus &&
         consensus_only >= params_.distrust_min_consensus_ratio * prior_only;
}

int OdometryGate::spread_cells(std::span<const Correspondence> correspondences,
                               const StereoGeometry& geometry) {
  const int grid = params_.distrust_grid;
  cells_.assign(static_cast<std::size_t>(grid * grid), 0);
  for (std::size_t k = 0; k < correspondences.size(); ++k) {
    if (!flags_[k]) continue;
    const auto cell = [&](double x, int size) {
      return std::clamp(static_cast<int>(x * grid / size), 0, grid - 1);
    };
    const int col = cell(correspondences[k].current.u_left, geometry.width);
    const int row = cell(correspondences[k].current.v, geometry.height);
    cells_[static_cast<std::size_t>(row * grid + col)] = 1;
  }
  return static_cast<int>(std::count(cells_.begin(), cells_.end(), 1));
}

void OdometryGate::classify(std::span<const Correspondence> correspondences, const MotionPrior& prior,
                            const StereoGeometry& geometry, std::span<TrackClass> verdicts) {
  outcome_ = {};
  prior_ = prior;
  ego_motion_ = prior.camera_delta;
  outcome_.tracks = static_cast<int>(correspondences.size());
  tracking_sigma_px_ = params_.tracking_sigma_px;
  outcome_.consistent = gate(correspondences, prior.camera_delta, prior.covariance, geometry, verdicts);
  const Eigen::Matrix<double, 6, 6> exact = Eigen::Matrix<double, 6, 6>::Zero();

  // Pass 2: refine on what the odometry accepted, gate tightly around the result and refine again on what
  // that keeps; use it when it stays within the odometry's uncertainty.
  if (params_.refine && outcome_.consistent >= params_.min_refine_tracks) {
    Eigen::Isometry3d motion = best_compatible_hypothesis(correspondences, verdicts, prior, geometry);
    int consistent = gate(correspondences, motion, exact, geometry, verdicts);
    bool ok = consistent >= params_.min_refine_tracks;
    for (int pass = 0; pass < params_.refine_passes && ok; ++pass) {
      flags_.resize(correspondences.size());
      for (std::size_t k = 0; k < correspondences.size(); ++k) {
        flags_[k] = verdicts[k] == TrackClass::kConsistent ? 1 : 0;
      }
      const RefineResult refined = refiner_.refine(correspondences, flags_, motion, 0, false);
      ok = refined.ok && refined.motion.matrix().allFinite();
      if (!ok) break;
      motion = refined.motion;
      measure_tracking_noise(correspondences, motion, geometry, verdicts);
      consistent = gate(correspondences, motion, exact, geometry, verdicts);
      ok = consistent >= params_.min_refine_tracks;
    }
    if (ok && mahalanobis2(motion, prior) <= params_.max_refine_mahalanobis2) {
      outcome_.refined = true;
      ego_motion_ = motion;
      outcome_.consistent = consistent;
      outcome_.wrong = outcome_.tracks - outcome_.consistent;
      return;
    }
    tracking_sigma_px_ = params_.tracking_sigma_px;
    outcome_.consistent = gate(correspondences, prior.camera_delta, prior.covariance, geometry, verdicts);
  }

  // The odometry and the tracks it accepted disagree, or it accepted too few: look for the motion most
  // tracks agree on, by vision alone.
  const double consistent_fraction =
      correspondences.empty() ? 1.0 : static_cast<double>(outcome_.consistent) / outcome_.tracks;
  const bool suspicious = params_.refine || consistent_fraction < params_.distrust_max_consistent_fraction;
  if (suspicious &&
      correspondences.size() >= static_cast<std::size_t>(std::max(3, params_.distrust_min_consensus))) {
    const RansacResult consensus = ransac_.estimate(correspondences, 0);
    if (consensus.found) {
      outcome_.rejected_consensus = ransac_.classify(correspondences, consensus.motion, 0, flags_);
      outcome_.consensus_cells = spread_cells(correspondences, geometry);
      const bool large = outcome_.rejected_consensus >= params_.distrust_min_consensus &&
                         outcome_.consensus_cells >= params_.distrust_min_cells;
      outcome_.consensus_found = true;
      outcome_.consensus_large = large;
      if (large && mahalanobis2(consensus.motion, prior) <= params_.max_refine_mahalanobis2) {
        // The odometry confirms the vision consensus: gate tightly around it.
        outcome_.refined = true;
        ego_motion_ = consensus.motion;
        outcome_.consistent = gate(correspondences, consensus.motion, exact, geometry, verdicts);
      } else {
        outcome_.consensus_wheel_like = large && wheels_can_explain(correspondences, consensus.motion, prior);
        if (outcome_.consensus_wheel_like && consensus_outweighs_prior(correspondences, prior, geometry)) {
          outcome_.prior_trusted = false;
          std::fill(verdicts.begin(), verdicts.end(), TrackClass::kUnclassified);
          outcome_.consistent = 0;
          outcome_.wrong = 0;
          return;
        }
      }
    }
  }
  outcome_.wrong = outcome_.tracks - outcome_.consistent;
}

std::optional<Eigen::Isometry3d> OdometryGate::overrule(const Eigen::Isometry3d* estimated) const {
  if (!outcome_.prior_trusted) return std::nullopt;
  if (estimated == nullptr) return ego_motion_;
  if (mahalanobis2(*estimated, prior_) <= params_.max_refine_mahalanobis2) return std::nullopt;
  // Small, bunched, or off the prior where wheels cannot be wrong.
  const bool disturber_consensus = outcome_.consensus_found && !outcome_.consensus_wheel_like;
  if (outcome_.refined || disturber_consensus) return ego_motion_;
  return std::nullopt;
}

}  // namespace ravon::vo
