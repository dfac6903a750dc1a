#pragma once
// One sweep cell: a scenario at one disturber coverage, driven once, with the VO run twice on the same
// frames: vision only (filter off) and with the wheel-odometry prediction and gate (filter on). On request
// a third run is the oracle control: the same prediction, with the gate replaced by the simulator's
// disturber mask (eval::MaskOracle).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "filter_mode.hpp"
#include "hal/result.hpp"
#include "map_score.hpp"
#include "mocks/sim/config.hpp"
#include "sim_head.hpp"
#include "trajectory_metrics.hpp"
#include "vo/params.hpp"

namespace ravon::sweep {

struct RunOptions {
  mocks::sim::Scenario scenario = mocks::sim::Scenario::kTrack20;
  std::uint64_t seed = 1;
  double coverage = 0;
  int width = 640;  // the rig is scaled to this size (fx with it)
  int height = 480;
  std::string overlay_dir;  // when set, the filter-on flow overlay of every frame is saved there as PNG
  bool oracle = false;      // also run the oracle control
  vo::Estimator estimator = vo::Estimator::kTwoFrame;  // of every mode's VO
  // Also build the local obstacle map from the filter-on run (its poses and the gate's wrong flow), once with
  // the wrong-flow masking and once without, and score both against the simulator.
  bool map = false;
  // With map: where map_<scenario>_cov<NN>_<estimator>_mask<on|off>.png go (MapScore::comparison).
  std::string map_picture_dir = {};
  // The cameras on the simulated pan/tilt unit (fixed: the fixed camera), and how each frame's extrinsics
  // are taken from the unit's samples.
  mocks::sim::HeadConfig head = {};
  HeadLookup head_lookup = HeadLookup::kInterpolated;
};

struct ModeResult {
  int frames = 0;
  double path_length_m = 0;
  double end_drift_percent = 0;
  double ate_m = 0;
  // The vehicle poses' rotation error, RMS, and that of each step (frame to frame, mean): where errors of a
  // moving head's extrinsics show, a constant one in the first, one that changes from frame to frame in both.
  double ate_deg = 0;
  double rpe1_deg = 0;
  int failures = 0;  // frames where the VO step failed (odometry bridged them in filter-on mode)
  // Filter on: steps whose vision pose the gate replaced (it left the trusted prior's uncertainty), and
  // among them those where vision found no pose at all, carried by the gate's motion or the odometry.
  int overruled_frames = 0, bridged_frames = 0;
  // Wrong-flow classification against the simulator (filter on: the gate; filter off: RANSAC's outliers;
  // oracle: the mask).
  long scored_tracks = 0, truly_wrong = 0, wrong_rejected = 0, rejected = 0, rejected_truly_bad = 0;
  double recall() const {
    return truly_wrong > 0 ? static_cast<double>(wrong_rejected) / static_cast<double>(truly_wrong) : 1.0;
  }
  double precision() const {
    return rejected > 0 ? static_cast<double>(rejected_truly_bad) / static_cast<double>(rejected) : 1.0;
  }
  // The odometry distrust (modes with a prior): frames where the simulator slips or spins the wheels.
  int slip_frames = 0, slip_frames_flagged = 0, distrusted_frames = 0;
  int stuck_frames = 0, stuck_frames_flagged = 0;  // standing while the wheels spin
  double median_step_ms = 0;
  int head_missing_frames = 0;  // frames whose head pose had no answer: vision only, previous extrinsics
};

// One VO step of one mode, to see which steps make the drift.
struct FrameRow {
  eval::FilterMode mode = eval::FilterMode::kOff;
  std::size_t frame = 0;
  bool ok = false;
  bool new_keyframe = false;
  bool distrusted = false;
  bool overruled = false;
  int inliers = 0;
  double disparity_offset_px = 0;  // the offset the estimator held after this step
  // Inliers of the vision estimate that moved on their own (issue 9's wrong flow); where the gate overruled
  // the estimate, the pose did not use them.
  int truly_wrong_inliers = 0;
  eval::MotionError step;  // the motion the pose took (where vision failed, the bridge's)
  // The odometry prior given to the step (filter on and oracle), and the gate's verdicts (filter on).
  std::optional<eval::MotionError> prior;
  int consistent = 0, wrong = 0;
  bool refined = false;
};

struct CellResult {
  RunOptions options;
  double measured_coverage = 0;  // mean disturber share of the left image
  ModeResult off, on;
  std::optional<ModeResult> oracle;                // with RunOptions::oracle
  std::optional<MapCellResult> map, map_unmasked;  // with RunOptions::map
  std::vector<FrameRow> frame_log;
};

hal::Result<CellResult> run_cell(const RunOptions& options);

}  // namespace ravon::sweep
