#pragma once
// Every tunable of the pipeline, with one set of defaults that serves every data set. Distances are
// given in baselines, so the same values hold for a 11 cm and a 54 cm stereo rig.
#include <cstdint>

namespace ravon::vo {

struct DetectorParams {
  int bucket_cols = 12;
  int bucket_rows = 4;
  int features_per_bucket = 12;
  int min_distance_px = 10;
  double harris_k = 0.04;
  double quality_level = 0.001;  // of the strongest response in the image
  int border_px = 12;
};

struct TrackerParams {
  int window_px = 11;
  int levels = 4;         // pyramid levels above the base image
  int check_levels = 0;   // the backward check starts at the forward result: the base level suffices
  int guided_levels = 2;  // a stereo search seeded with the previous disparity needs fewer levels
  int max_iterations = 10;
  double epsilon = 0.02;
  double min_eigen_threshold = 1e-4;
  double forward_backward_px = 0.5;
};

struct StereoParams {
  double max_dy_px = 1.0;
  double min_disparity_px = 0.5;
  double max_disparity_px = 200.0;
  double left_right_px = 0.5;  // left-right consistency of the match
  double min_depth_baselines = 2.0;
  double max_depth_baselines = 160.0;
  double disparity_sigma_px = 0.3;  // the match's disparity noise, for the depth uncertainty
};

struct RansacParams {
  int hypotheses = 256;
  int block_size = 0;  // observations per preemption block; 0 picks it from the count
  double inlier_threshold_px = 2.0;
  double min_sample_spread_baselines = 0.5;  // the minimal sample's points must lie apart
  std::uint64_t seed = 42;
};

struct RefineParams {
  int iterations = 8;
  // Stop once a step moves the pose less than this (metres plus radians): 1e-6 is a thousandth of what
  // half a pixel of noise resolves at KITTI's range, so further steps change nothing that can be measured.
  double converged_step = 1e-6;
  double converged_offset_px = 1e-5;
  double huber_px = 1.0;
  double pixel_sigma_px = 0.5;
  bool estimate_disparity_offset = true;
  int offset_window_frames = 30;
  double offset_prior_sigma_px = 0.5;  // pulls the windowed offset to zero when the data say little
};

struct KeyframeParams {
  double min_translation_baselines = 0.1;
  double min_rotation_deg = 0.5;
  double min_tracked_fraction = 0.6;  // below it, a new keyframe is taken
};

struct FailureParams {
  int min_inliers = 12;
  double min_image_stddev = 2.0;  // grey levels; below it the frame is black or blinded
  double gain_tolerance = 0.04;   // brightness changes beyond this share are compensated
};

enum class Estimator : std::uint8_t {
  kTwoFrame,  // the paper's: each frame's pose from its tracks to the keyframe alone
  kWindow,    // the sliding window (DESIGN.md step 8b) refines the two-frame estimate
};
const char* to_string(Estimator estimator);  // "two-frame" or "window"

struct WindowParams {
  // Poses in the window besides the current frame's. 4 and 3 iterations: on KITTI 06 and track20 at 40 %
  // (seeds 1-3) as accurate as 6-10 keyframes and 4 iterations, and half the solve time.
  int keyframes = 4;
  int max_iterations = 3;
  double pixel_sigma_px = 0.5;
  double huber_px = 1.0;
  // A landmark's observation whose reprojection at the initial estimate is further off than this never
  // enters the problem: the front end's inliers are within a few pixels, so it can only be a bad track.
  double max_initial_error_px = 8.0;
  bool wheel_factor = true;
  // Odometry samples further from the frame than this (old, or interpolated across a long gap) have their
  // factor's information scaled by (full_weight_age_s / age)^2.
  double full_weight_age_s = 0.02;
};

struct OdometryParams {
  Estimator estimator = Estimator::kTwoFrame;
  WindowParams window;
  DetectorParams detector;
  TrackerParams tracker;
  StereoParams stereo;
  RansacParams ransac;
  RefineParams refine;
  KeyframeParams keyframe;
  FailureParams failure;
};

}  // namespace ravon::vo
