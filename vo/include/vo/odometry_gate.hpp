#pragma once
// The wrong-optical-flow filter (DESIGN.md step 6) and the distrust of the odometry itself.
//
// 1. Coarse gate: each landmark is moved by the odometry prior and projected into the images at t. A
//    track whose left-image position or disparity lands further from the prediction than the gate is
//    wrong flow. The gate, in pixels, is sqrt(min_gate^2 + k^2 sigma^2), where sigma^2 is the largest
//    variance that the prior's covariance (which grows with the odometry's own covariance and the sample's
//    age, see camera_prior) and the landmark's depth uncertainty put on the predicted position, plus the
//    tracking noise.
// 2. Odometry-anchored refinement: the coarse gate's tracks can hold the static world and disturbers slow
//    enough to fit the odometry's slack, each a rigid motion. They are peeled off one by one (the best
//    supported 3-point motion the prior allows, among the tracks left; samples drawn from the tracks nearest
//    the prediction first, and more of them while the best support is a small share), and the one most
//    probable under the prior, log(support) - m2/2, is refined on its support; if it stays within the prior's
//    uncertainty every track is gated again around it with only the tracking and depth noise. Planar odometry
//    cannot see the pitch and roll of rough ground; this pass removes that slack from the gate.
// 3. Distrust: when pass 2 cannot confirm the odometry (the coarse gate accepted too few tracks, or their
//    motion lies outside the odometry's uncertainty), a vision-only preemptive RANSAC looks for the motion
//    most tracks agree on. If that consensus is large, spread over the image, at least
//    distrust_min_consensus_ratio times the tracks the odometry's motion explains without slack, and
//    incompatible with the odometry, but differs from it only in what wheels measure (the forward distance
//    and the yaw: max_beyond_wheels_mahalanobis2 bounds the rest), then the odometry is wrong (slip,
//    spinning wheels, a wheel in the air), not the world: every track is left unclassified (the step runs
//    vision-only) and prior_trusted() says so. A consensus that also slides sideways, lifts or tilts against
//    the odometry is a disturber's.
//    A consensus that the odometry does confirm is used for the tight gate instead. Each frame is judged
//    afresh, so the filter recovers as soon as odometry and vision agree again.
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "vo/params.hpp"
#include "vo/pose_refiner.hpp"
#include "vo/preemptive_ransac.hpp"
#include "vo/track_filter.hpp"

namespace ravon::vo {

struct GateParams {
  // One image coordinate of a tracked or matched point, for the coarse gate around the odometry. Around
  // a motion vision confirmed, the gate uses the noise that motion's consistent tracks show, not below
  // min_tracking_sigma_px.
  double tracking_sigma_px = 0.5;
  double min_tracking_sigma_px = 0.1;
  double disparity_sigma_px = 0.3;
  double gate_sigmas = 3.0;
  double min_gate_px = 1.0;  // half the 2 px off the ego flow at which a track's flow counts as wrong
  // Pass 2
  bool refine = true;
  int min_refine_tracks = 12;
  int refine_passes = 3;
  // Pass 2's 3-point hypotheses (closed form, from the coarse gate's tracks) per peeled motion, at least;
  // over these the sampling pool grows from the tracks nearest the prediction to all of them.
  int hypotheses = 200;
  int max_hypotheses = 1000;            // drawn while the best support found is a small share
  double hypothesis_confidence = 0.99;  // of drawing one sample from that support alone
  double hypothesis_inlier_px = 2.0;
  std::uint64_t seed = 7;
  int max_clusters = 4;  // rigid motions peeled off the coarse gate's tracks (the world and disturbers)
  double max_refine_mahalanobis2 = 22.5;  // chi^2(6) at 0.999: the refined motion must fit the prior
  // chi^2(4) at 0.999: beyond what wrong wheels can cause (forward distance and yaw), a consensus that
  // stands for the odometry's own error must fit the prior.
  double max_beyond_wheels_mahalanobis2 = 18.5;
  // Distrust of the odometry
  double distrust_max_consistent_fraction = 0.4;
  int distrust_min_consensus = 24;
  // Tracks only the consensus explains per track only the odometry's motion explains (tracking noise only).
  double distrust_min_consensus_ratio = 2.0;
  double distrust_inlier_px = 2.0;
  int distrust_grid = 4;  // the image is cut into grid x grid cells
  int distrust_min_cells = 6;
};

struct GateOutcome {
  int tracks = 0;
  int consistent = 0;
  int wrong = 0;
  bool refined = false;
  bool prior_trusted = true;
  int rejected_consensus = 0;    // the vision-only consensus, where pass 2 could not confirm the odometry
  int consensus_cells = 0;       // grid cells it covers
  bool consensus_found = false;  // the two counts above hold one
  bool consensus_large = false;  // at least distrust_min_consensus tracks over distrust_min_cells cells
  // Large, not confirmed by the odometry, and off it only as wrong wheels make it.
  bool consensus_wheel_like = false;
};

class OdometryGate : public TrackFilter {
 public:
  OdometryGate(const GateParams& gate, const OdometryParams& odometry, const StereoGeometry& geometry);

  void classify(std::span<const Correspondence> correspondences, const MotionPrior& prior,
                const StereoGeometry& geometry, std::span<TrackClass> verdicts) override;
  bool prior_trusted() const override { return outcome_.prior_trusted; }
  // With a trusted prior: where vision found no pose, the motion pass 2 confirmed, or else the odometry's
  // own, carries the step. Where pass 2 confirmed a motion, the pose estimated on the consistent tracks
  // must lie within the prior's uncertainty (max_refine_mahalanobis2); one outside it rests on disturbers
  // that slipped through or on too few tracks, and the confirmed motion replaces it. Without a confirmed
  // motion the odometry's own replaces such a pose only where vision's consensus was a disturber's: small,
  // bunched in a few cells, or off the prior in ways wrong wheels cannot cause. A large, spread consensus
  // that wheels can explain is the world's: a slipping wheel can be wrong by less than the distrust sees,
  // and vision keeps its pose.
  std::optional<Eigen::Isometry3d> overrule(const Eigen::Isometry3d* estimated) const override;
  const GateOutcome& outcome() const { return outcome_; }
  const GateParams& params() const { return params_; }

 private:
  // Gates every correspondence around `motion` with that motion's covariance; returns the consistent count.
  // An empty `verdicts` only counts.
  int gate(std::span<const Correspondence> correspondences, const Eigen::Isometry3d& motion,
           const Eigen::Matrix<double, 6, 6>& covariance, const StereoGeometry& geometry,
           std::span<TrackClass> verdicts) const;
  double mahalanobis2(const Eigen::Isometry3d& motion, const MotionPrior& prior) const;
  // The Mahalanobis distance^2 from the prior that remains once the best forward-distance and yaw errors
  // of the wheels are taken out; 0 where the prior does not say which directions those are.
  double beyond_wheels_mahalanobis2(const Eigen::Isometry3d& motion, const MotionPrior& prior) const;
  // Sets tracking_sigma_px_ from the image residuals around `motion` of the tracks `verdicts` holds
  // consistent (their median, as of a 2D Gaussian), for the next gate around that motion.
  void measure_tracking_noise(std::span<const Correspondence> correspondences,
                              const Eigen::Isometry3d& motion, const StereoGeometry& geometry,
                              std::span<const TrackClass> verdicts);
  // How many 3-track samples to draw when the best found so far is supported by `support` of `candidates`.
  int enough_hypotheses(int support, std::size_t candidates) const;
  // The rigid motion, among those the coarse gate's tracks support, most probable under the prior; the
  // prior's own motion when none inside its bound has min_refine_tracks supporting tracks.
  Eigen::Isometry3d best_compatible_hypothesis(std::span<const Correspondence> correspondences,
                                               std::span<const TrackClass> verdicts, const MotionPrior& prior,
                                               const StereoGeometry& geometry);
  // Whether the consensus (its support in flags_), refined on its support, differs from the prior only as
  // wrong wheels make it differ.
  bool wheels_can_explain(std::span<const Correspondence> correspondences, const Eigen::Isometry3d& consensus,
                          const MotionPrior& prior);
  // The consensus in flags_ against the tracks that the odometry's motion explains without slack.
  bool consensus_outweighs_prior(std::span<const Correspondence> correspondences, const MotionPrior& prior,
                                 const StereoGeometry& geometry);
  // The grid cells that the correspondences flagged in flags_ cover in the current image.
  int spread_cells(std::span<const Correspondence> correspondences, const StereoGeometry& geometry);

  GateParams params_;
  PreemptiveRansac ransac_;
  PoseRefiner refiner_;
  GateOutcome outcome_;
  MotionPrior prior_;             // of the last classify()
  Eigen::Isometry3d ego_motion_;  // the motion pass 2 confirmed, else the prior's
  std::vector<std::uint8_t> flags_;
  std::vector<std::uint32_t> candidates_;
  std::vector<std::pair<double, std::uint32_t>> ranked_;  // candidates and their error under the prior
  std::vector<TrackClass> scratch_;
  std::vector<double> residuals_;
  double tracking_sigma_px_ = 0;
  std::mt19937_64 rng_;
  std::vector<int> cells_;
};

}  // namespace ravon::vo
