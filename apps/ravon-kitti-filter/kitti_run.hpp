#pragma once
// The KITTI filter sweep: the real stereo frames of a KITTI sequence with pasted moving disturbers at a
// chosen coverage, the VO run twice on the same frames: vision only (filter off) and with the derived wheel
// odometry's prediction and gate (filter on, the vo library's default gate). On request a third run is the
// oracle control: the same prediction, with the gate replaced by the paste mask (eval::MaskOracle). The
// frames and the derived odometry are loaded once and shared by every coverage.
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "derived_odometry.hpp"
#include "filter_mode.hpp"
#include "hal/calibration.hpp"
#include "hal/geometry.hpp"
#include "hal/result.hpp"
#include "pasted_disturbers.hpp"
#include "trajectory_metrics.hpp"
#include "vo/odometry_delta.hpp"
#include "vo/params.hpp"

namespace ravon::kitti_filter {

struct RunOptions {
  std::filesystem::path sequence;  // <root>/sequences/NN with poses in <root>/poses/NN.txt
  std::size_t frames = 0;          // the first N frames; 0: all
  DerivedOdometryOptions odometry;
  PasteOptions paste;       // its coverage is set per cell
  std::string overlay_dir;  // when set, the filter-on flow overlay of every frame is saved there as PNG
  bool oracle = false;      // also run the oracle control
};

struct ModeResult {
  int frames = 0;
  double path_length_m = 0;
  double end_drift_percent = 0;
  double ate_m = 0;
  double rpe1_percent = 0;
  int failures = 0;           // failed VO steps (filter on and oracle: the odometry bridged them)
  int distrusted_frames = 0;  // filter on: frames where the gate judged the odometry wrong
  int overruled_frames = 0;   // filter on: frames where the gate replaced the vision pose
  // Wrong-flow classification against the paste mask (filter on: the gate; filter off: RANSAC's outliers;
  // oracle: the mask itself).
  // Truly wrong: a track that starts on a patch whose own motion differs from the ego-motion flow at the
  // patch's depth by more than 2 px. A rejection is right when the track lies on a patch at the keyframe or
  // now; rejections of real-image tracks count against precision.
  long scored_tracks = 0, truly_wrong = 0, wrong_rejected = 0, rejected = 0, rejected_on_paste = 0;
  long inliers_on_paste = 0;  // pasted tracks that the pose estimate used: what leaked through
  double recall() const {
    return truly_wrong > 0 ? static_cast<double>(wrong_rejected) / static_cast<double>(truly_wrong) : 1.0;
  }
  double precision() const {
    return rejected > 0 ? static_cast<double>(rejected_on_paste) / static_cast<double>(rejected) : 1.0;
  }
};

// One VO step of one mode, to see where pasted tracks leak.
struct FrameRow {
  eval::FilterMode mode = eval::FilterMode::kOff;
  std::size_t frame = 0;
  bool ok = false;
  bool new_keyframe = false;
  bool distrusted = false;
  bool overruled = false;
  int stereo_matched = 0, inliers = 0;
  long truly_wrong = 0, wrong_rejected = 0, rejected = 0, rejected_on_paste = 0, inliers_on_paste = 0;
  // The gate (filter on): its verdicts, whether pass 2 refined the motion, and the vision-only consensus it
  // weighed against the odometry.
  int consistent = 0, wrong = 0;
  bool refined = false;
  int rejected_consensus = 0, consensus_cells = 0;
  // Against KITTI's ground truth: the motion the pose took (where vision failed, the bridge's), and the
  // derived odometry's prior where the step had one (filter on and oracle).
  eval::MotionError step{};
  std::optional<eval::MotionError> prior{};
};

struct CellResult {
  vo::Estimator estimator = vo::Estimator::kTwoFrame;  // of every mode's VO
  double coverage_target = 0;
  double coverage_measured = 0;  // mean pasted share of the left image
  ModeResult off, on;
  std::optional<ModeResult> oracle;  // with RunOptions::oracle
  std::vector<FrameRow> frame_log;
};

class KittiFilterRun {
 public:
  static hal::Result<KittiFilterRun> create(const RunOptions& options);

  hal::Result<CellResult> run_cell(double coverage, vo::Estimator estimator = vo::Estimator::kTwoFrame) const;

  std::size_t frames() const { return left_.size(); }
  const std::vector<std::int64_t>& stamps_ns() const { return stamps_ns_; }
  // deltas()[i] is the derived odometry from frame i to frame i + 1.
  const std::vector<vo::OdometryDelta>& deltas() const { return deltas_; }
  const DerivedOdometry& odometry() const { return odometry_; }
  const RunOptions& options() const { return options_; }

 private:
  KittiFilterRun(const RunOptions& options, DerivedOdometry odometry)
      : options_(options), odometry_(std::move(odometry)) {}

  RunOptions options_;
  DerivedOdometry odometry_;
  hal::StereoCalibration calibration_;
  std::vector<cv::Mat> left_, right_;
  std::vector<std::int64_t> stamps_ns_;
  std::vector<hal::StampedPose> truth_;
  std::vector<vo::OdometryDelta> deltas_;
};

}  // namespace ravon::kitti_filter
