#pragma once
// What ravon-vo writes and shows, on the pipeline's output thread: the per-frame CSV, the trajectory (TUM and
// KITTI) and the wheel-odometry trajectory, flow-overlay PNGs, the live view (live_view.hpp), the console's
// progress bar (finite sources) or status line (live ones), and at the end the top-view plot and the metrics.
#include <atomic>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "covariance_log.hpp"
#include "frame_log.hpp"
#include "hal/calibration.hpp"
#include "live_view.hpp"
#include "odometry_input/wheel_trajectory.hpp"
#include "pipeline/latency_stats.hpp"
#include "pipeline_run.hpp"
#include "thinned_path.hpp"
#include "timesync/chrony_monitor.hpp"
#include "trajectory_io.hpp"
#include "trajectory_metrics.hpp"

namespace ravon::apps {

struct OutputOptions {
  std::filesystem::path folder;
  std::optional<std::filesystem::path> overlay_folder;
  bool window = false;              // the live view; needs $DISPLAY
  hal::CameraIntrinsics camera;     // the left camera's: the live view's field of view and first size
  std::size_t expected_frames = 0;  // 0: live, a status line instead of a progress bar
  TruthFrame truth_frame = TruthFrame::kVehicle;
  std::string description;
  std::optional<timesync::ChronyMonitorConfig> ntp;
  bool odometry = false;                               // the rig has odometry: write its trajectory
  vo::Estimator estimator = vo::Estimator::kTwoFrame;  // the window's: write trajectory.cov
};

class Outputs final : public PoseSink {
 public:
  static hal::Result<std::unique_ptr<Outputs>> open(const OutputOptions& options,
                                                    const Eigen::Isometry3d& vehicle_from_camera);
  ~Outputs() override;

  void on_pose(const PoseRecord& record) override;
  // Writes the trajectories and the plot, flushes everything and prints the summary. False on a write error.
  bool finish(const RunSummary& summary);

  std::size_t poses() const { return poses_; }

 private:
  // Written pose by pose, so that memory stays flat however long a live run lasts.
  struct TrajectoryFiles {
    eval::TrajectoryWriter tum, kitti;
    std::optional<eval::TrajectoryWriter> wheels;
    std::optional<CovarianceLog> covariance;
  };
  Outputs(const OutputOptions& options, FrameLog log, TrajectoryFiles files,
          const Eigen::Isometry3d& vehicle_from_camera);
  void console(const PoseRecord& record);
  std::string ntp_state() const;

  OutputOptions options_;
  FrameLog log_;
  TrajectoryFiles files_;
  odometry_input::WheelTrajectory wheels_;
  std::size_t poses_ = 0;
  eval::Trajectory truth_, estimate_with_truth_;  // only sources with ground truth, which are finite
  ThinnedPath estimate_path_, wheel_path_;        // for the top view of a run without ground truth
  pipeline::LatencyStats step_, window_;
  bool write_failed_ = false;
  cv::Mat overlay_;  // reused from frame to frame
  std::optional<LiveView> view_;
  // The status line's window: poses and their inliers and wrong-flow tracks since it was last printed.
  std::int64_t status_since_ns_ = 0;
  int status_poses_ = 0;
  long status_inliers_ = 0, status_wrong_ = 0, status_matched_ = 0;
  // NTP: checked every few seconds on a thread of its own (chronyc blocks).
  mutable std::mutex ntp_mutex_;
  std::string ntp_;
  std::jthread ntp_thread_;
};

}  // namespace ravon::apps
