#include "outputs.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "metrics_report.hpp"
#include "top_view_plot.hpp"
#include "trajectory_io.hpp"
#include "vo/flow_overlay.hpp"

namespace ravon::apps {
namespace {

bool terminal() {
  static const bool is_terminal = isatty(STDERR_FILENO) != 0;
  return is_terminal;
}

// A progress bar on a terminal; in a log, a line every tenth of the run.
void progress(std::size_t done, std::size_t total, double last_ms) {
  if (!terminal()) {
    if (total >= 10 && done % (total / 10) != 0 && done != total) return;
    std::fprintf(stderr, "%zu/%zu frames, last %.2f ms\n", done, total, last_ms);
    return;
  }
  const int width = 40;
  const int filled = total > 0 ? static_cast<int>(width * std::min(done, total) / total) : 0;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu  %6.2f ms",
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done, total, last_ms);
  std::fflush(stderr);
}

// What the trajectory files hold, in their headers (TUM) and names (KITTI, which has no comments).
const char* frame_name(TruthFrame frame) {
  return frame == TruthFrame::kLeftCamera ? "left_camera" : "vehicle";
}

std::string tum_header(const char* what, TruthFrame frame) {
  const char* axes =
      frame == TruthFrame::kLeftCamera
          ? "world_from_left_camera, the rectified left camera's axes (x right, y down, z forward); "
            "world: that camera at the first frame"
          : "world_from_vehicle, the vehicle's axes (x forward, y left, z up); world: the vehicle at "
            "the first frame";
  return std::string("# ") + what + ": " + axes + "\n# timestamp[s] tx ty tz qx qy qz qw\n";
}

// The top view of the frame the trajectory is written in: a camera's x-z (z forward), a vehicle's x-y.
LiveTopViewAxes top_view_axes(const OutputOptions& options, const Eigen::Isometry3d& vehicle_from_camera) {
  LiveTopViewAxes axes;
  if (options.truth_frame == TruthFrame::kLeftCamera) {
    axes.vertical = 2;
    axes.forward = axes.optical = Eigen::Vector3d::UnitZ();
  } else {
    axes.optical = vehicle_from_camera.linear() * Eigen::Vector3d::UnitZ();
  }
  if (options.camera.fx > 0 && options.camera.width > 0)
    axes.horizontal_fov_rad = 2 * std::atan(0.5 * options.camera.width / options.camera.fx);
  return axes;
}

}  // namespace

hal::Result<std::unique_ptr<Outputs>> Outputs::open(const OutputOptions& options,
                                                    const Eigen::Isometry3d& vehicle_from_camera) {
  std::error_code ec;
  std::filesystem::create_directories(options.folder, ec);
  if (ec)
    return hal::make_error(hal::ErrorCode::kIo, options.folder.string() + ": cannot create: " + ec.message());
  if (options.overlay_folder) {
    std::filesystem::create_directories(*options.overlay_folder, ec);
    if (ec) {
      return hal::make_error(hal::ErrorCode::kIo,
                             options.overlay_folder->string() + ": cannot create: " + ec.message());
    }
  }
  auto log = FrameLog::open(options.folder / "frames.csv");
  if (!log) return tl::unexpected(log.error());
  auto tum = eval::TrajectoryWriter::open(options.folder / "trajectory.tum", eval::TrajectoryFormat::kTum,
                                          tum_header("ravon-vo trajectory", options.truth_frame));
  if (!tum) return tl::unexpected(tum.error());
  auto kitti = eval::TrajectoryWriter::open(
      options.folder / (std::string("trajectory_") + frame_name(options.truth_frame) + ".kitti"),
      eval::TrajectoryFormat::kKitti);
  if (!kitti) return tl::unexpected(kitti.error());
  TrajectoryFiles files{std::move(*tum), std::move(*kitti), std::nullopt, std::nullopt};
  if (options.odometry) {
    auto wheels = eval::TrajectoryWriter::open(options.folder / "wheels.tum", eval::TrajectoryFormat::kTum,
                                               tum_header("wheel odometry", options.truth_frame));
    if (!wheels) return tl::unexpected(wheels.error());
    files.wheels = std::move(*wheels);
  }
  if (options.estimator == vo::Estimator::kWindow) {
    auto covariance = CovarianceLog::open(options.folder / "trajectory.cov");
    if (!covariance) return tl::unexpected(covariance.error());
    files.covariance = std::move(*covariance);
  }
  return std::unique_ptr<Outputs>(
      new Outputs(options, std::move(*log), std::move(files), vehicle_from_camera));
}

Outputs::Outputs(const OutputOptions& options, FrameLog log, TrajectoryFiles files,
                 const Eigen::Isometry3d& vehicle_from_camera)
    : options_(options),
      log_(std::move(log)),
      files_(std::move(files)),
      wheels_(options.truth_frame == TruthFrame::kLeftCamera ? odometry_input::TrajectoryFrame::kLeftCamera
                                                             : odometry_input::TrajectoryFrame::kVehicle,
              vehicle_from_camera) {
  if (options_.window) {
    view_.emplace(LiveViewOptions{options_.folder, top_view_axes(options_, vehicle_from_camera),
                                  options_.estimator, options_.camera.width > 0 ? options_.camera.width : 640,
                                  options_.camera.height > 0 ? options_.camera.height : 480});
  }
  if (options_.ntp) {
    ntp_thread_ = std::jthread([this, config = *options_.ntp](const std::stop_token& stop) {
      const timesync::ChronyMonitor monitor(config);
      while (!stop.stop_requested()) {
        const timesync::SyncHealth health = monitor.check();
        {
          std::lock_guard lock(ntp_mutex_);
          ntp_ = timesync::to_string(health.state);
        }
        for (int i = 0; i < 50 && !stop.stop_requested(); ++i) {
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
      }
    });
  }
}

Outputs::~Outputs() = default;

std::string Outputs::ntp_state() const {
  std::lock_guard lock(ntp_mutex_);
  return ntp_.empty() ? "checking" : ntp_;
}

void Outputs::on_pose(const PoseRecord& record) {
  log_.write(record);
  const bool camera_truth = options_.truth_frame == TruthFrame::kLeftCamera;
  const Eigen::Isometry3d& pose = camera_truth ? record.camera_pose : record.vehicle_pose;
  ++poses_;
  files_.tum.append(record.t_ns, pose);
  files_.kitti.append(record.t_ns, pose);
  const auto& covariance = camera_truth ? record.camera_covariance : record.vehicle_covariance;
  if (files_.covariance && covariance) files_.covariance->write(record.t_ns, *covariance);
  estimate_path_.add(pose);
  if (record.truth) {
    truth_.push_back(*record.truth);
    estimate_with_truth_.push_back(pose);
  }
  std::optional<Eigen::Isometry3d> wheel_pose;
  if (files_.wheels) {
    wheel_pose = wheels_.add(record.odometry);
    if (wheel_pose) {
      files_.wheels->append(record.t_ns, *wheel_pose);
      wheel_path_.add(*wheel_pose);
    }
  }
  step_.add(static_cast<std::int64_t>(record.report.times.total_ms * 1e6));
  if (record.report.window.active)
    window_.add(static_cast<std::int64_t>(record.report.window.solve_ms * 1e6));
  if (!record.left_image.empty()) {
    vo::draw_flow_overlay(record.left_image, record.report, overlay_);
    if (options_.overlay_folder) {
      char name[32];
      std::snprintf(name, sizeof name, "%06llu.png", static_cast<unsigned long long>(record.index));
      if (!cv::imwrite((*options_.overlay_folder / name).string(), overlay_) && !write_failed_) {
        spdlog::error("{}: cannot write", (*options_.overlay_folder / name).string());
        write_failed_ = true;
      }
    }
  }
  if (view_) {
    const std::string time_health = options_.ntp ? ntp_state() : std::string();
    view_->show(record, pose, record.left_image.empty() ? cv::Mat() : overlay_, wheel_pose, record.truth,
                time_health);
  }
  console(record);
}

void Outputs::console(const PoseRecord& record) {
  if (options_.expected_frames > 0) {
    progress(poses_, options_.expected_frames, record.report.times.total_ms);
    return;
  }
  const std::int64_t now = steady_ns();
  if (status_since_ns_ == 0) status_since_ns_ = now;
  ++status_poses_;
  status_inliers_ += record.report.inliers;
  status_wrong_ += record.wrong_flow;
  status_matched_ += record.report.stereo_matched;
  if (now - status_since_ns_ < 1'000'000'000) return;
  const double seconds = static_cast<double>(now - status_since_ns_) * 1e-9;
  const double wrong_percent =
      status_matched_ > 0 ? 100.0 * static_cast<double>(status_wrong_) / static_cast<double>(status_matched_)
                          : 0;
  char line[256];
  std::snprintf(line, sizeof line,
                "%5.1f fps  inliers %4ld  wrong flow %4.1f%%  odometry %-8s%s%s  drops %llu%s",
                status_poses_ / seconds, status_inliers_ / std::max(status_poses_, 1), wrong_percent,
                record.odometry.vision_only() ? odometry_input::to_string(record.odometry.reason) : "ok",
                options_.ntp ? "  ntp " : "", options_.ntp ? ntp_state().c_str() : "",
                static_cast<unsigned long long>(record.dropped), record.camera_lost ? "  CAMERA LOST" : "");
  std::fprintf(stderr, terminal() ? "\r%-110s" : "%s\n", line);
  std::fflush(stderr);
  status_since_ns_ = now;
  status_poses_ = 0;
  status_inliers_ = status_wrong_ = status_matched_ = 0;
}

bool Outputs::finish(const RunSummary& summary) {
  if (terminal()) std::fprintf(stderr, "\n");
  bool ok = log_.close() && !write_failed_;
  const std::filesystem::path& out = options_.folder;
  for (eval::TrajectoryWriter* file :
       {&files_.tum, &files_.kitti, files_.wheels ? &*files_.wheels : nullptr}) {
    if (file == nullptr) continue;
    if (auto closed = file->close(); !closed) {
      spdlog::error("{}", closed.error().message);
      ok = false;
    }
  }
  if (files_.covariance && !files_.covariance->close()) {
    spdlog::error("{}: write failed", (out / "trajectory.cov").string());
    ok = false;
  }
  const bool camera_truth = options_.truth_frame == TruthFrame::kLeftCamera;
  std::printf(
      "frames %zu, vo failures %zu, camera lost %zu, vision only %zu, prior distrusted %zu, overruled by the "
      "filter %zu, clock steps %zu%s\n",
      summary.poses, summary.vo_failures, summary.camera_lost, summary.vision_only, summary.distrusted,
      summary.overruled, summary.clock_steps, summary.stopped ? " (stopped by a signal)" : "");
  std::printf("estimator %s, median vo step %.2f ms", vo::to_string(options_.estimator),
              step_.percentile_ms(50));
  if (options_.estimator == vo::Estimator::kWindow) {
    std::printf(" (of it the window's solve %.2f ms, p99 %.2f ms)", window_.percentile_ms(50),
                window_.percentile_ms(99));
  }
  std::printf("\n");
  for (const QueueReport& q : summary.queues) {
    std::printf("queue %-14s %-11s pushed %llu, dropped %llu, high water %zu\n", q.name.c_str(),
                pipeline::to_string(q.policy), static_cast<unsigned long long>(q.statistics.pushed),
                static_cast<unsigned long long>(q.statistics.dropped), q.statistics.high_water);
  }
  if (summary.exposure_to_pose.count > 0) {
    std::printf("latency exposure -> pose: %s\n", pipeline::format(summary.exposure_to_pose).c_str());
  }
  std::printf("latency receive -> pose: %s\n", pipeline::format(summary.ingest_to_pose).c_str());
  if (summary.waited_for_clock > 0) {
    std::printf("not in the latencies: the first %zu frames, which waited for the camera clock's mapping\n",
                summary.waited_for_clock);
  }
  if (summary.unreadable_images > 0) {
    std::printf("unreadable images: %zu (bridged as lost frames)\n", summary.unreadable_images);
  }
  if (summary.out_of_order > 0) {
    std::printf("frames dropped as stamped before the pose before them: %zu\n", summary.out_of_order);
  }
  if (summary.camera_timeouts > 0 || summary.source_errors > 0) {
    std::printf("camera timeouts %zu, source errors %zu\n", summary.camera_timeouts, summary.source_errors);
  }
  std::printf("trajectory: %s (%s frame)\n", (out / "trajectory.tum").c_str(),
              camera_truth ? "left camera" : "vehicle");
  if (options_.odometry) {
    std::printf("wheel odometry: %s (%zu frames without a delta)\n", (out / "wheels.tum").c_str(),
                wheels_.skipped());
  }
  if (truth_.size() >= 2) {
    std::printf("%s", eval::format_metrics(eval::evaluate(estimate_with_truth_, truth_)).c_str());
    if (auto plot =
            eval::write_top_view(out / "top_view.png", estimate_with_truth_, truth_, options_.description);
        !plot) {
      spdlog::warn("{}", plot.error().message);
    }
    (void)eval::write_kitti(out / (std::string("groundtruth_") + frame_name(options_.truth_frame) + ".kitti"),
                            truth_);
  } else {
    std::printf("no ground truth: no metrics\n");
    // A live run: the estimate against the wheel odometry, or alone.
    if (const eval::Trajectory estimate = estimate_path_.poses(); estimate.size() >= 2) {
      if (auto plot = eval::write_top_view(out / "top_view.png", estimate, wheel_path_.poses(),
                                           options_.description, "wheel odometry");
          !plot) {
        spdlog::warn("{}", plot.error().message);
      }
    }
  }
  std::fflush(stdout);
  return ok;
}

}  // namespace ravon::apps
