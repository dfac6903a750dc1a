// The VO and filter parameters: every key optional, an absent one keeps vo's default. Ranges refuse only
// what would break the pipeline (zero buckets, negative thresholds), not what is merely unusual.
#include "read_helpers.hpp"
#include "sections.hpp"

namespace ravon::rig::detail {
namespace {

void read_detector(YamlSection section, vo::DetectorParams& p) {
  read_positive(section, "bucket_cols", p.bucket_cols);
  read_positive(section, "bucket_rows", p.bucket_rows);
  read_positive(section, "features_per_bucket", p.features_per_bucket);
  read_at_least(section, "min_distance_px", p.min_distance_px, 0);
  read_positive(section, "harris_k", p.harris_k);
  read_positive(section, "quality_level", p.quality_level);
  read_at_least(section, "border_px", p.border_px, 0);
  section.finish();
}

void read_tracker(YamlSection section, vo::TrackerParams& p) {
  read_at_least(section, "window_px", p.window_px, 3);
  read_at_least(section, "levels", p.levels, 0);
  read_at_least(section, "check_levels", p.check_levels, 0);
  read_at_least(section, "guided_levels", p.guided_levels, 0);
  read_positive(section, "max_iterations", p.max_iterations);
  read_positive(section, "epsilon", p.epsilon);
  read_positive(section, "min_eigen_threshold", p.min_eigen_threshold);
  read_positive(section, "forward_backward_px", p.forward_backward_px);
  section.finish();
}

void read_stereo(YamlSection section, vo::StereoParams& p) {
  read_positive(section, "max_dy_px", p.max_dy_px);
  read_at_least(section, "min_disparity_px", p.min_disparity_px, 0.0);
  read_positive(section, "max_disparity_px", p.max_disparity_px);
  read_positive(section, "left_right_px", p.left_right_px);
  read_at_least(section, "min_depth_baselines", p.min_depth_baselines, 0.0);
  read_positive(section, "max_depth_baselines", p.max_depth_baselines);
  read_positive(section, "disparity_sigma_px", p.disparity_sigma_px);
  if (p.max_disparity_px <= p.min_disparity_px)
    section.error("max_disparity_px", "must exceed min_disparity_px");
  if (p.max_depth_baselines <= p.min_depth_baselines)
    section.error("max_depth_baselines", "must exceed min_depth_baselines");
  section.finish();
}

void read_ransac(YamlSection section, vo::RansacParams& p) {
  read_positive(section, "hypotheses", p.hypotheses);
  read_at_least(section, "block_size", p.block_size, 0);
  read_positive(section, "inlier_threshold_px", p.inlier_threshold_px);
  read_at_least(section, "min_sample_spread_baselines", p.min_sample_spread_baselines, 0.0);
  section.optional("seed", p.seed);
  section.finish();
}

void read_refine(YamlSection section, vo::RefineParams& p) {
  read_at_least(section, "iterations", p.iterations, 0);
  read_at_least(section, "converged_step", p.converged_step, 0.0);
  read_at_least(section, "converged_offset_px", p.converged_offset_px, 0.0);
  read_positive(section, "huber_px", p.huber_px);
  read_positive(section, "pixel_sigma_px", p.pixel_sigma_px);
  section.optional("estimate_disparity_offset", p.estimate_disparity_offset);
  read_positive(section, "offset_window_frames", p.offset_window_frames);
  read_positive(section, "offset_prior_sigma_px", p.offset_prior_sigma_px);
  section.finish();
}

void read_keyframe(YamlSection section, vo::KeyframeParams& p) {
  read_at_least(section, "min_translation_baselines", p.min_translation_baselines, 0.0);
  read_at_least(section, "min_rotation_deg", p.min_rotation_deg, 0.0);
  read_fraction(section, "min_tracked_fraction", p.min_tracked_fraction);
  section.finish();
}

void read_failure(YamlSection section, vo::FailureParams& p) {
  read_at_least(section, "min_inliers", p.min_inliers, 3);
  read_at_least(section, "min_image_stddev", p.min_image_stddev, 0.0);
  section.finish();
}

void read_window(YamlSection section, vo::WindowParams& p) {
  read_positive(section, "keyframes", p.keyframes);
  if (p.keyframes > 30) section.error("keyframes", "must be 30 or fewer, got " + shown(p.keyframes));
  read_positive(section, "max_iterations", p.max_iterations);
  read_positive(section, "pixel_sigma_px", p.pixel_sigma_px);
  read_positive(section, "huber_px", p.huber_px);
  read_positive(section, "max_initial_error_px", p.max_initial_error_px);
  section.optional("wheel_factor", p.wheel_factor);
  read_positive(section, "full_weight_age_s", p.full_weight_age_s);
  section.finish();
}

void read_uncertainty(YamlSection section, vo::OdometryUncertainty& p) {
  read_at_least(section, "tilt_sigma_rad_per_m", p.tilt_sigma_rad_per_m, 0.0);
  read_at_least(section, "vertical_sigma_m_per_m", p.vertical_sigma_m_per_m, 0.0);
  read_at_least(section, "min_translation_sigma_m", p.min_translation_sigma_m, 0.0);
  read_at_least(section, "min_rotation_sigma_rad", p.min_rotation_sigma_rad, 0.0);
  section.finish();
}

}  // namespace

void read_vo(YamlSection section, vo::OdometryParams& params) {
  static constexpr EnumNames<vo::Estimator, 2> kEstimators{
      {{"two-frame", vo::Estimator::kTwoFrame}, {"window", vo::Estimator::kWindow}}};
  read_enum(section, "estimator", params.estimator, kEstimators, false);
  read_window(section.section("window"), params.window);
  read_detector(section.section("detector"), params.detector);
  read_tracker(section.section("tracker"), params.tracker);
  read_stereo(section.section("stereo"), params.stereo);
  read_ransac(section.section("ransac"), params.ransac);
  read_refine(section.section("refine"), params.refine);
  read_keyframe(section.section("keyframe"), params.keyframe);
  read_failure(section.section("failure"), params.failure);
  section.finish();
}

void read_filter(YamlSection section, FilterConfig& filter) {
  vo::GateParams& gate = filter.gate;
  read_positive(section, "tracking_sigma_px", gate.tracking_sigma_px);
  read_positive(section, "min_tracking_sigma_px", gate.min_tracking_sigma_px);
  read_positive(section, "disparity_sigma_px", gate.disparity_sigma_px);
  read_positive(section, "gate_sigmas", gate.gate_sigmas);
  read_at_least(section, "min_gate_px", gate.min_gate_px, 0.0);
  section.optional("refine", gate.refine);
  read_at_least(section, "min_refine_tracks", gate.min_refine_tracks, 3);
  read_positive(section, "hypotheses", gate.hypotheses);
  read_positive(section, "max_hypotheses", gate.max_hypotheses);
  read_fraction(section, "hypothesis_confidence", gate.hypothesis_confidence);
  read_positive(section, "max_refine_mahalanobis2", gate.max_refine_mahalanobis2);
  read_positive(section, "max_beyond_wheels_mahalanobis2", gate.max_beyond_wheels_mahalanobis2);
  read_fraction(section, "distrust_max_consistent_fraction", gate.distrust_max_consistent_fraction);
  read_at_least(section, "distrust_min_consensus", gate.distrust_min_consensus, 3);
  read_positive(section, "distrust_min_consensus_ratio", gate.distrust_min_consensus_ratio);
  read_positive(section, "distrust_inlier_px", gate.distrust_inlier_px);
  read_positive(section, "distrust_grid", gate.distrust_grid);
  read_at_least(section, "distrust_min_cells", gate.distrust_min_cells, 0);
  if (std::int64_t{gate.distrust_min_cells} > std::int64_t{gate.distrust_grid} * gate.distrust_grid)
    section.error("distrust_min_cells", "must not exceed distrust_grid squared");
  read_uncertainty(section.section("odometry_uncertainty"), filter.odometry_uncertainty);
  section.finish();
}

}  // namespace ravon::rig::detail
