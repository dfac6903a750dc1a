#include "sweep_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <vector>

#include "local_map/local_mapper.hpp"
#include "mask_oracle.hpp"
#include "mocks/sim/flow_truth.hpp"
#include "mocks/sim/world.hpp"
#include "sim_odometry.hpp"
#include "trajectory_metrics.hpp"
#include "vo/flow_overlay.hpp"
#include "vo/odometry_gate.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::sweep {

using eval::FilterMode;

namespace {

constexpr double kWrongFlowPx = 2.0;  // the definition of truly wrong flow

// One VO run with the bookkeeping the scores need.
struct Mode {
  Mode(FilterMode mode_kind, vo::StereoOdometry vo_odometry)
      : kind(mode_kind), odometry(std::move(vo_odometry)) {}
  FilterMode kind;
  vo::StereoOdometry odometry;
  std::optional<mocks::sim::GroundTruthFrame> key_truth;  // the truth of the VO's current keyframe
  Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d first_extrinsics = Eigen::Isometry3d::Identity();  // the rectified camera at frame 0
  std::vector<Eigen::Isometry3d> vehicle_poses;
  std::vector<double> step_ms;
  ModeResult result;
};

bool restarts_keyframe(const vo::FrameReport& r) {
  return r.new_keyframe || r.failure == vo::FailureReason::kTooFewFeatures ||
         r.failure == vo::FailureReason::kTooFewInliers;
}

// A track on a disturber whose own motion took it more than 2 px off the ego-motion flow.
bool moved_on_its_own(const mocks::sim::PixelMotion& motion) {
  return motion.object_id != 0 && motion.true_in_front && motion.ego_in_front &&
         (motion.true_position - motion.ego_position).norm() > kWrongFlowPx;
}

void score_tracks(Mode& mode, const mocks::sim::GroundTruthFrame& current,
                  const hal::CameraIntrinsics& pinhole, bool filtered) {
  if (!mode.key_truth) return;
  const vo::FrameReport& report = mode.odometry.report();
  for (const vo::TrackReport& t : report.tracks) {
    bool rejected = false;
    if (filtered) {
      if (t.classification == vo::TrackClass::kUnclassified) continue;
      rejected = t.classification == vo::TrackClass::kWrongFlow;
    } else {
      if (t.status != vo::TrackStatus::kInlier && t.status != vo::TrackStatus::kOutlier) continue;
      rejected = t.status == vo::TrackStatus::kOutlier;
    }
    const auto motion = mocks::sim::pixel_motion(*mode.key_truth, current, pinhole,
                                                 Eigen::Vector2d(t.previous.x, t.previous.y));
    if (!motion) continue;
    ++mode.result.scored_tracks;
    const bool on_disturber = motion->object_id != 0;
    const Eigen::Vector2d measured(t.current.x, t.current.y);
    const bool measured_inconsistent =
        !motion->ego_in_front || (measured - motion->ego_position).norm() > kWrongFlowPx;
    if (moved_on_its_own(*motion)) {
      ++mode.result.truly_wrong;
      if (rejected) ++mode.result.wrong_rejected;
    }
    if (rejected) {
      ++mode.result.rejected;
      if (on_disturber || measured_inconsistent) ++mode.result.rejected_truly_bad;
    }
  }
}

int truly_wrong_inliers(const Mode& mode, const mocks::sim::GroundTruthFrame& current,
                        const hal::CameraIntrinsics& pinhole) {
  if (!mode.key_truth) return 0;
  int count = 0;
  for (const vo::TrackReport& t : mode.odometry.report().tracks) {
    if (t.status != vo::TrackStatus::kInlier) continue;
    const auto motion = mocks::sim::pixel_motion(*mode.key_truth, current, pinhole,
                                                 Eigen::Vector2d(t.previous.x, t.previous.y));
    if (motion && moved_on_its_own(*motion)) ++count;
  }
  return count;
}

void finish(Mode& mode, const std::vector<Eigen::Isometry3d>& truth) {
  const eval::TrajectoryMetrics m = eval::evaluate(mode.vehicle_poses, truth);
  mode.result.frames = m.frames;
  mode.result.path_length_m = m.path_length_m;
  mode.result.end_drift_percent = m.end_drift_percent;
  mode.result.ate_m = m.ate_rmse_m;
  mode.result.rpe1_deg = m.rpe1.rotation_deg;
  double square_sum = 0;
  const std::vector<eval::MotionError> errors = eval::pose_errors(mode.vehicle_poses, truth);
  for (const eval::MotionError& e : errors) square_sum += e.rotation_deg * e.rotation_deg;
  mode.result.ate_deg = errors.empty() ? 0 : std::sqrt(square_sum / static_cast<double>(errors.size()));
  if (!mode.step_ms.empty()) {
    auto mid = mode.step_ms.begin() + static_cast<std::ptrdiff_t>(mode.step_ms.size() / 2);
    std::nth_element(mode.step_ms.begin(), mid, mode.step_ms.end());
    mode.result.median_step_ms = *mid;
  }
}

struct MapRun {
  local_map::LocalMapper mapper;
  std::optional<MapScore> score;
};

// The filter-on run's pose and wrong flow into each map, at the map's own rate.
void update_maps(std::vector<MapRun>& maps, const Mode& on, const mocks::sim::GroundTruthFrame& truth,
                 bool pose_ok, std::vector<cv::Point2f>& wrong_flow) {
  wrong_flow.clear();
  for (const vo::TrackReport& track : on.odometry.report().tracks)
    if (track.classification == vo::TrackClass::kWrongFlow) wrong_flow.push_back(track.current);
  const Eigen::Isometry3d odom_from_camera = on.first_extrinsics * on.camera_pose;
  local_map::MapFrame frame{truth.true_ns,
                            on.odometry.rectified_left(),
                            on.odometry.rectified_right(),
                            odom_from_camera,
                            odom_from_camera * on.odometry.vehicle_from_camera().inverse(),
                            wrong_flow};
  for (MapRun& run : maps) {
    run.score->observe(truth);
    if (!pose_ok || !run.mapper.due(truth.true_ns)) continue;
    run.mapper.update(frame);
    run.score->on_map(run.mapper.grid(), truth.true_ns, run.mapper.times().total_ms);
  }
}

}  // namespace

hal::Result<CellResult> run_cell(const RunOptions& options) {
  mocks::sim::SimConfig config;
  config.seed = options.seed;
  config.scenario = options.scenario;
  config.disturbers.coverage = options.coverage;
  const double scale = static_cast<double>(options.width) / config.rig.width;
  config.rig.width = options.width;
  config.rig.height = options.height;
  config.rig.fx *= scale;
  config.rig.fy *= scale;
  config.rig.cx = (options.width - 1) / 2.0;
  config.rig.cy = (options.height - 1) / 2.0;
  config.head = options.head;
  auto world = mocks::sim::SimWorld::create(config);
  if (!world) return tl::unexpected(world.error());
  auto wheels = SimOdometry::create(**world);
  if (!wheels) return tl::unexpected(wheels.error());
  const bool moving_head = options.head.profile != mocks::sim::HeadProfile::kFixed;
  std::optional<SimHead> head;
  if (moving_head) {
    auto created = SimHead::create(**world);
    if (!created) return tl::unexpected(created.error());
    head.emplace(std::move(*created));
  }
  std::vector<Mode> modes;
  modes.reserve(3);
  for (const FilterMode kind : {FilterMode::kOff, FilterMode::kOn, FilterMode::kOracle}) {
    if (kind == FilterMode::kOracle && !options.oracle) continue;
    vo::OdometryParams params;
    params.estimator = options.estimator;
    auto odometry = vo::StereoOdometry::create((*world)->calibration(), params);
    if (!odometry) return tl::unexpected(odometry.error());
    modes.emplace_back(kind, std::move(*odometry));
  }
  Mode& on = modes[1];
  vo::OdometryGate gate(vo::GateParams{}, vo::OdometryParams{}, on.odometry.geometry());
  on.odometry.set_track_filter(&gate);
  eval::MaskOracle oracle;
  if (options.oracle) modes[2].odometry.set_track_filter(&oracle);
  const hal::CameraIntrinsics& pinhole = (*world)->calibration().left;
  std::vector<MapRun> maps;
  if (options.map) {
    const vo::StereoGeometry& g = on.odometry.geometry();
    const local_map::RectifiedStereo camera{g.fx, g.fy, g.cx, g.cy, g.baseline, g.disparity_shift};
    maps.reserve(2);
    for (const bool masked : {true, false}) {
      local_map::LocalMapParams params;
      params.mask.enabled = masked;
      maps.push_back(MapRun{local_map::LocalMapper(params, camera), std::nullopt});
    }
  }
  std::vector<cv::Point2f> wrong_flow;

  CellResult cell;
  cell.options = options;
  std::vector<Eigen::Isometry3d> truth;
  std::optional<Eigen::Isometry3d> first_vehicle;
  Eigen::Isometry3d previous_camera_truth = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d previous_head = Eigen::Isometry3d::Identity();
  double coverage_sum = 0;
  cv::Mat overlay;
  for (std::size_t i = 0;; ++i) {
    auto frame = (*world)->next_frame();
    if (!frame) {
      if (frame.error().code == hal::ErrorCode::kEndOfStream) break;
      return tl::unexpected(frame.error());
    }
    const auto& t = frame->truth;
    if (!first_vehicle) {
      first_vehicle = t.world_from_vehicle;
      for (MapRun& run : maps) run.score.emplace(**world, *first_vehicle, local_map::LocalMapParams{});
    }
    // The raw left camera on the vehicle as the unit's samples give it (a frame without an answer keeps the
    // previous frame's, and goes vision only), and the rectified extrinsics before and now.
    const Eigen::Isometry3d previous_extrinsics = on.odometry.vehicle_from_camera();
    std::optional<Eigen::Isometry3d> head_pose;
    bool head_missing = false;
    if (head) {
      head_pose = options.head_lookup == HeadLookup::kTruth
                      ? t.vehicle_from_left
                      : head->vehicle_from_camera(t.true_ns, options.head_lookup);
      head_missing = !head_pose;
      if (head_missing) {
        for (Mode& mode : modes) ++mode.result.head_missing_frames;
        if (i > 0) head_pose = previous_head;
      }
    }
    const Eigen::Isometry3d extrinsics =
        head_pose ? on.odometry.rectified_extrinsics(*head_pose) : on.odometry.vehicle_from_camera();
    if (head_pose) previous_head = *head_pose;
    const Eigen::Isometry3d camera_truth =
        t.world_from_vehicle * on.odometry.rectified_extrinsics(t.vehicle_from_left);
    const Eigen::Isometry3d true_delta = camera_truth.inverse() * previous_camera_truth;
    previous_camera_truth = camera_truth;
    truth.push_back(first_vehicle->inverse() * t.world_from_vehicle);
    coverage_sum += t.disturber_share;

    std::optional<vo::MotionPrior> prior;
    if (i > 0 && !head_missing) {
      if (auto delta = wheels->delta((*world)->frame_true_ns(i - 1), t.true_ns)) {
        prior = vo::camera_prior(*delta, previous_extrinsics, extrinsics);
      }
    }
    bool on_ok = false;
    for (Mode& mode : modes) {
      // The oracle and the gate get the same prediction; only the classification differs.
      const bool filtered = mode.kind != FilterMode::kOff;
      if (mode.kind == FilterMode::kOracle) {
        oracle.set_masks(mode.key_truth ? mode.key_truth->object_id : cv::Mat(), t.object_id);
      }
      const vo::StepResult step = mode.odometry.step(frame->stereo, filtered && prior ? &*prior : nullptr,
                                                     head_pose ? &*head_pose : nullptr);
      const vo::FrameReport& report = mode.odometry.report();
      if (mode.kind == FilterMode::kOn) on_ok = step.ok;
      mode.step_ms.push_back(report.times.total_ms);
      Eigen::Isometry3d delta = step.camera_delta;
      if (i > 0 && !step.ok) {
        ++mode.result.failures;
        // DESIGN.md step 8: where vision fails, the odometry carries the pose (the modes with a prior).
        if (filtered && prior) delta = prior->camera_delta;
      }
      mode.camera_pose = mode.camera_pose * delta.inverse();
      if (i == 0) mode.first_extrinsics = mode.odometry.vehicle_from_camera();
      mode.vehicle_poses.push_back(mode.first_extrinsics * mode.camera_pose *
                                   mode.odometry.vehicle_from_camera().inverse());
      score_tracks(mode, t, pinhole, filtered);
      if (i > 0) {
        FrameRow row;
        row.mode = mode.kind;
        row.frame = i;
        row.ok = step.ok;
        row.new_keyframe = report.new_keyframe;
        row.distrusted = report.prior_distrusted;
        row.overruled = report.filter_overruled;
        row.inliers = report.inliers;
        row.disparity_offset_px = report.disparity_offset_px;
        row.truly_wrong_inliers = truly_wrong_inliers(mode, t, pinhole);
        row.step = eval::motion_error(delta, true_delta);
        if (filtered && prior) row.prior = eval::motion_error(prior->camera_delta, true_delta);
        if (mode.kind == FilterMode::kOn && prior) {
          row.consistent = gate.outcome().consistent;
          row.wrong = gate.outcome().wrong;
          row.refined = gate.outcome().refined;
        }
        cell.frame_log.push_back(row);
      }
      if (filtered) {
        const auto state = (*world)->trajectory().at(t.true_ns);
        const bool slipping = state.slip > 0.05 || state.spin_mps > 0.05;
        if (slipping) ++mode.result.slip_frames;
        if (report.prior_distrusted) ++mode.result.distrusted_frames;
        if (report.filter_overruled) ++mode.result.overruled_frames;
        if (report.filter_overruled && report.inliers == 0) ++mode.result.bridged_frames;
        if (slipping && report.prior_distrusted) ++mode.result.slip_frames_flagged;
        const bool stuck = state.speed_mps < 0.05 && state.spin_mps > 0.05;
        if (stuck) ++mode.result.stuck_frames;
        if (stuck && report.prior_distrusted) ++mode.result.stuck_frames_flagged;
      }
      if (mode.kind == FilterMode::kOn && !options.overlay_dir.empty()) {
        const hal::Image& image = frame->stereo.left.image;
        const cv::Mat left(image.height(), image.width(), CV_8UC1, const_cast<std::uint8_t*>(image.data()),
                           image.stride());
        vo::draw_flow_overlay(left, report, overlay);
        char name[96];
        std::snprintf(name, sizeof name, "/%s_cov%02d_%05zu.png", mocks::sim::to_string(options.scenario),
                      static_cast<int>(std::lround(100 * options.coverage)), i);
        if (!cv::imwrite(options.overlay_dir + name, overlay)) {
          return tl::unexpected(
              hal::Error{hal::ErrorCode::kIo, "cannot write " + options.overlay_dir + name});
        }
      }
      if (restarts_keyframe(report)) {
        mode.key_truth = t;
        mode.key_truth->depth_m = t.depth_m.clone();
        mode.key_truth->object_id = t.object_id.clone();
      }
    }
    if (!maps.empty()) update_maps(maps, on, t, i == 0 || on_ok, wrong_flow);
  }
  if (truth.size() < 2) {
    return tl::unexpected(
        hal::Error{hal::ErrorCode::kInvalidData, "the scenario rendered fewer than 2 frames"});
  }
  cell.measured_coverage = coverage_sum / static_cast<double>(truth.size());
  for (Mode& mode : modes) finish(mode, truth);
  cell.off = modes[0].result;
  cell.on = modes[1].result;
  if (options.oracle) cell.oracle = modes[2].result;
  if (!maps.empty()) {
    cell.map = maps[0].score->finish();
    cell.map_unmasked = maps[1].score->finish();
    for (const auto& [run, masking] : {std::pair{&maps[0], "on"}, std::pair{&maps[1], "off"}}) {
      char name[96];
      std::snprintf(
          name, sizeof name, "/map_%s_cov%02d_%s_mask%s.png", mocks::sim::to_string(options.scenario),
          static_cast<int>(std::lround(100 * options.coverage)), vo::to_string(options.estimator), masking);
      if (!cv::imwrite(options.map_picture_dir + name, run->score->comparison()))
        return tl::unexpected(
            hal::Error{hal::ErrorCode::kIo, "cannot write " + options.map_picture_dir + name});
    }
  }
  return cell;
}

}  // namespace ravon::sweep
