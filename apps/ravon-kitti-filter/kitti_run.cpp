#include "kitti_run.hpp"

#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <optional>

#include "mask_oracle.hpp"
#include "mocks/dataset/image_files.hpp"
#include "mocks/dataset/stereo_dataset.hpp"
#include "trajectory_metrics.hpp"
#include "vo/flow_overlay.hpp"
#include "vo/hal_transform.hpp"
#include "vo/odometry_gate.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::kitti_filter {

using eval::FilterMode;

namespace {

constexpr double kWrongFlowPx = 2.0;  // issue 9's definition of truly wrong flow

// One VO run with the bookkeeping the scores need.
struct Mode {
  Mode(FilterMode mode_kind, vo::StereoOdometry vo_odometry)
      : kind(mode_kind), odometry(std::move(vo_odometry)) {}
  FilterMode kind;
  vo::StereoOdometry odometry;
  std::optional<std::size_t> key_frame;  // the VO's current keyframe, and its paste mask
  cv::Mat key_ids;
  Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();
  eval::Trajectory camera_poses;
  ModeResult result;
};

bool restarts_keyframe(const vo::FrameReport& r) {
  return r.new_keyframe || r.failure == vo::FailureReason::kTooFewFeatures ||
         r.failure == vo::FailureReason::kTooFewInliers;
}

std::uint8_t id_at(const cv::Mat& ids, const cv::Point2f& p) {
  const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
  if (ids.empty() || x < 0 || y < 0 || x >= ids.cols || y >= ids.rows) return 0;
  return ids.at<std::uint8_t>(y, x);
}

// What scoring needs to know about the rig and the truth.
struct Scene {
  const hal::CameraIntrinsics& pinhole;
  double baseline_m;
  const eval::Trajectory& truth;  // world_from_camera per frame
  const PastedDisturbers& paste;
};

// Does a track starting on patch `patch` at the keyframe move by more than 2 px off the flow that the
// camera's own motion gives a point at the patch's depth?
bool moves_on_its_own(const Scene& s, const cv::Point2f& previous, int patch, std::size_t key,
                      std::size_t now) {
  const PatchState& a = s.paste.state(key, patch);
  const PatchState& b = s.paste.state(now, patch);
  const Eigen::Vector2d start(previous.x, previous.y);
  const Eigen::Vector2d truly = start + Eigen::Vector2d(b.x - a.x, b.y - a.y);
  const double depth = s.pinhole.fx * s.baseline_m / a.disparity;
  const Eigen::Vector3d point((start.x() - s.pinhole.cx) * depth / s.pinhole.fx,
                              (start.y() - s.pinhole.cy) * depth / s.pinhole.fy, depth);
  const Eigen::Vector3d moved = s.truth[now].inverse() * s.truth[key] * point;
  if (moved.z() < 0.1) return true;
  const Eigen::Vector2d ego(s.pinhole.fx * moved.x() / moved.z() + s.pinhole.cx,
                            s.pinhole.fy * moved.y() / moved.z() + s.pinhole.cy);
  return (truly - ego).norm() > kWrongFlowPx;
}

void score_tracks(Mode& mode, const Scene& scene, const cv::Mat& ids, std::size_t now, bool filtered) {
  if (!mode.key_frame) return;
  ModeResult& r = mode.result;
  for (const vo::TrackReport& t : mode.odometry.report().tracks) {
    const std::uint8_t key_id = id_at(mode.key_ids, t.previous);
    const bool on_paste = key_id != 0 || id_at(ids, t.current) != 0;
    // Counted whatever the verdict: a step the gate left vision-only can leak as well.
    if (on_paste && t.status == vo::TrackStatus::kInlier) ++r.inliers_on_paste;
    bool rejected = false;
    if (filtered) {
      if (t.classification == vo::TrackClass::kUnclassified) continue;
      rejected = t.classification == vo::TrackClass::kWrongFlow;
    } else {
      if (t.status != vo::TrackStatus::kInlier && t.status != vo::TrackStatus::kOutlier) continue;
      rejected = t.status == vo::TrackStatus::kOutlier;
    }
    ++r.scored_tracks;
    if (key_id != 0 && moves_on_its_own(scene, t.previous, key_id - 1, *mode.key_frame, now)) {
      ++r.truly_wrong;
      if (rejected) ++r.wrong_rejected;
    }
    if (rejected) {
      ++r.rejected;
      if (on_paste) ++r.rejected_on_paste;
    }
  }
}

FrameRow frame_row(const Mode& mode, const ModeResult& before, std::size_t frame,
                   const vo::GateOutcome* gate) {
  const vo::FrameReport& report = mode.odometry.report();
  const ModeResult& r = mode.result;
  FrameRow row{.mode = mode.kind,
               .frame = frame,
               .ok = report.ok,
               .new_keyframe = report.new_keyframe,
               .distrusted = report.prior_distrusted,
               .overruled = report.filter_overruled,
               .stereo_matched = report.stereo_matched,
               .inliers = report.inliers,
               .truly_wrong = r.truly_wrong - before.truly_wrong,
               .wrong_rejected = r.wrong_rejected - before.wrong_rejected,
               .rejected = r.rejected - before.rejected,
               .rejected_on_paste = r.rejected_on_paste - before.rejected_on_paste,
               .inliers_on_paste = r.inliers_on_paste - before.inliers_on_paste};
  if (gate) {
    row.consistent = gate->consistent;
    row.wrong = gate->wrong;
    row.refined = gate->refined;
    row.rejected_consensus = gate->rejected_consensus;
    row.consensus_cells = gate->consensus_cells;
  }
  return row;
}

void finish(Mode& mode, const eval::Trajectory& truth) {
  const eval::TrajectoryMetrics m = eval::evaluate(mode.camera_poses, truth);
  mode.result.frames = m.frames;
  mode.result.path_length_m = m.path_length_m;
  mode.result.end_drift_percent = m.end_drift_percent;
  mode.result.ate_m = m.ate_rmse_m;
  mode.result.rpe1_percent = m.rpe1.translation_percent;
}

}  // namespace

hal::Result<KittiFilterRun> KittiFilterRun::create(const RunOptions& options) {
  auto dataset = mocks::dataset::load_stereo_dataset(options.sequence);
  if (!dataset) return tl::unexpected(dataset.error());
  if (dataset->ground_truth.empty() ||
      dataset->ground_truth_frame != mocks::dataset::GroundTruthFrame::kLeftCamera) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           options.sequence.string() + ": needs a KITTI sequence with its poses file");
  }
  std::size_t frames = dataset->pairs.size();
  if (options.frames > 0) frames = std::min(frames, options.frames);
  if (frames < 2)
    return hal::make_error(hal::ErrorCode::kInvalidData, options.sequence.string() + ": fewer than 2 frames");
  std::vector<hal::StampedPose> truth(dataset->ground_truth.begin(),
                                      dataset->ground_truth.begin() + static_cast<std::ptrdiff_t>(frames));
  auto odometry = DerivedOdometry::create(truth, options.odometry);
  if (!odometry) return tl::unexpected(odometry.error());

  KittiFilterRun run(options, std::move(*odometry));
  run.truth_ = std::move(truth);
  run.calibration_ = dataset->calibration;
  run.calibration_.body_from_left = kitti_body_from_left();
  mocks::dataset::ImageFileReader reader;
  for (std::size_t i = 0; i < frames; ++i) {
    const auto& pair = dataset->pairs[i];
    for (const auto& [file, images] :
         {std::pair{&pair.left_file, &run.left_}, std::pair{&pair.right_file, &run.right_}}) {
      auto image = reader.read(*file, run.calibration_.left.width, run.calibration_.left.height);
      if (!image) return tl::unexpected(image.error());
      if (image->format() != hal::PixelFormat::kMono8) {
        return hal::make_error(hal::ErrorCode::kInvalidData, file->string() + ": not an 8-bit grey image");
      }
      images->push_back(cv::Mat(image->height(), image->width(), CV_8UC1,
                                const_cast<std::uint8_t*>(image->data()), image->stride())
                            .clone());
    }
    run.stamps_ns_.push_back(pair.left_stamps.host_arrival.ns);
  }
  for (std::size_t i = 1; i < frames; ++i) {
    auto delta = run.odometry_.delta(run.stamps_ns_[i - 1], run.stamps_ns_[i]);
    if (!delta) return tl::unexpected(delta.error());
    run.deltas_.push_back(*delta);
  }
  return run;
}

hal::Result<CellResult> KittiFilterRun::run_cell(double coverage, vo::Estimator estimator) const {
  PasteOptions paste_options = options_.paste;
  paste_options.coverage = coverage;
  const hal::CameraIntrinsics& pinhole = calibration_.left;
  const double baseline_m = -calibration_.right_from_left.translation[0];
  auto paste = PastedDisturbers::create(paste_options, pinhole.width, pinhole.height, pinhole.fx, baseline_m,
                                        frames());
  if (!paste) return tl::unexpected(paste.error());
  std::vector<Mode> modes;
  modes.reserve(3);
  for (const FilterMode kind : {FilterMode::kOff, FilterMode::kOn, FilterMode::kOracle}) {
    if (kind == FilterMode::kOracle && !options_.oracle) continue;
    vo::OdometryParams params;
    params.estimator = estimator;
    auto odometry = vo::StereoOdometry::create(calibration_, params);
    if (!odometry) return tl::unexpected(odometry.error());
    modes.emplace_back(kind, std::move(*odometry));
  }
  Mode& on = modes[1];
  vo::OdometryGate gate(vo::GateParams{}, vo::OdometryParams{}, on.odometry.geometry());
  on.odometry.set_track_filter(&gate);
  eval::MaskOracle oracle;
  if (options_.oracle) modes[2].odometry.set_track_filter(&oracle);

  eval::Trajectory truth;
  for (const auto& p : truth_) truth.push_back(vo::to_isometry(p.pose));
  const Scene scene{pinhole, baseline_m, truth, *paste};
  CellResult cell;
  cell.estimator = estimator;
  cell.coverage_target = coverage;
  cell.coverage_measured = paste->mean_coverage();
  cv::Mat left, right, ids, overlay;
  for (std::size_t i = 0; i < frames(); ++i) {
    left_[i].copyTo(left);
    right_[i].copyTo(right);
    paste->paste(i, left, right, ids);
    std::optional<vo::MotionPrior> prior;
    if (i > 0) prior = vo::camera_prior(deltas_[i - 1], on.odometry.vehicle_from_camera());
    for (Mode& mode : modes) {
      // The oracle and the gate get the same prediction; only the classification differs.
      const bool filtered = mode.kind != FilterMode::kOff;
      if (mode.kind == FilterMode::kOracle) oracle.set_masks(mode.key_ids, ids);
      const vo::StepResult step = mode.odometry.step(left, right, i, filtered && prior ? &*prior : nullptr);
      const vo::FrameReport& report = mode.odometry.report();
      Eigen::Isometry3d delta = step.camera_delta;
      if (i > 0 && !step.ok) {
        ++mode.result.failures;
        // DESIGN.md step 8: where vision fails, the odometry carries the pose (the modes with a prior).
        if (filtered && prior) delta = prior->camera_delta;
      }
      mode.camera_pose = mode.camera_pose * delta.inverse();
      mode.camera_poses.push_back(mode.camera_pose);
      const ModeResult before = mode.result;
      score_tracks(mode, scene, ids, i, filtered);
      if (filtered && report.prior_distrusted) ++mode.result.distrusted_frames;
      if (filtered && report.filter_overruled) ++mode.result.overruled_frames;
      const bool gated = mode.kind == FilterMode::kOn && prior;
      FrameRow row = frame_row(mode, before, i, gated ? &gate.outcome() : nullptr);
      if (i > 0) {
        const Eigen::Isometry3d true_delta = truth[i].inverse() * truth[i - 1];
        row.step = eval::motion_error(delta, true_delta);
        if (filtered && prior) row.prior = eval::motion_error(prior->camera_delta, true_delta);
      }
      cell.frame_log.push_back(row);
      if (mode.kind == FilterMode::kOn && !options_.overlay_dir.empty()) {
        vo::draw_flow_overlay(left, report, overlay);
        char name[64];
        std::snprintf(name, sizeof name, "/cov%02d_%05zu.png", static_cast<int>(std::lround(100 * coverage)),
                      i);
        if (!cv::imwrite(options_.overlay_dir + name, overlay)) {
          return hal::make_error(hal::ErrorCode::kIo, "cannot write " + options_.overlay_dir + name);
        }
      }
      if (restarts_keyframe(report)) {
        mode.key_frame = i;
        ids.copyTo(mode.key_ids);
      }
    }
  }
  for (Mode& mode : modes) finish(mode, truth);
  cell.off = modes[0].result;
  cell.on = modes[1].result;
  if (options_.oracle) cell.oracle = modes[2].result;
  return cell;
}

}  // namespace ravon::kitti_filter
