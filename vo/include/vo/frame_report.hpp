#pragma once
// What one step did, for logs, CSV and a flow overlay. The per-track list is reused frame to frame.
#include <cstdint>
#include <opencv2/core/types.hpp>
#include <vector>

namespace ravon::vo {

enum class FailureReason : std::uint8_t {
  kNone,
  kEmptyImage,
  kSizeMismatch,
  kUnsupportedFormat,
  kBlankImage,       // black, blinded or covered: too little contrast to track
  kIdenticalFrames,  // the same image as the previous frame (a duplicated frame)
  kTooFewFeatures,
  kTooFewInliers,
  kNumericalFailure,
};
const char* to_string(FailureReason reason);

enum class TrackStatus : std::uint8_t {
  kLost,      // the temporal tracker lost it
  kNoStereo,  // tracked, but no trusted stereo match at t or t-1
  kOutlier,   // rejected by RANSAC / refinement
  kInlier,    // used for the pose
  kFiltered,  // dropped before pose estimation by the track filter
};

// The track filter's verdict (DESIGN.md step 6); kUnclassified where no filter ran.
enum class TrackClass : std::uint8_t { kUnclassified, kConsistent, kWrongFlow };

struct TrackReport {
  cv::Point2f previous;  // in the reference (keyframe) left image
  cv::Point2f current;   // in the current left image
  TrackStatus status = TrackStatus::kLost;
  TrackClass classification = TrackClass::kUnclassified;
};

struct StageTimes {
  double rectify_ms = 0, pyramid_ms = 0, track_ms = 0, stereo_ms = 0, ransac_ms = 0, refine_ms = 0,
         detect_ms = 0, total_ms = 0;
};

// What the sliding window did on this frame (DESIGN.md step 8b); all zero with the two-frame estimator.
struct WindowReport {
  bool active = false;   // the window refined this frame's pose
  int frames = 0;        // poses in the problem, the current frame's included
  int landmarks = 0;     // tracks the problem held
  int observations = 0;  // stereo reprojection factors
  int wheel_factors = 0;
  bool wheel_factor = false;  // this frame's odometry factor was in the problem
  double wheel_weight = 0;    // the scale of its information (0 where absent)
  int iterations = 0;
  double solve_ms = 0;  // problem, solve and covariance
};

struct FrameReport {
  std::uint64_t sequence = 0;
  bool ok = false;
  FailureReason failure = FailureReason::kNone;
  bool new_keyframe = false;
  bool prior_distrusted = false;  // the track filter judged the motion prior wrong: this step is vision-only
  // The track filter replaced the vision estimate: outside the trusted prior's uncertainty, or none found.
  bool filter_overruled = false;
  int features = 0;  // in the reference frame
  int tracked = 0;
  int stereo_matched = 0;  // tracked and with a 3D point at both times
  int inliers = 0;
  int hypotheses_scored = 0;
  double reprojection_rms_px = 0;
  double disparity_offset_px = 0;
  double gain_correction = 1;  // the brightness factor applied to match the keyframe
  StageTimes times;
  WindowReport window;
  std::vector<TrackReport> tracks;
};

}  // namespace ravon::vo
