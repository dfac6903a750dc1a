// ravon-vo: runs the stereo visual odometry on the simulated world, a KITTI sequence or an ASL/EuRoC
// recording; writes the trajectory (TUM and KITTI), a per-frame CSV, and prints a summary with metrics
// when ground truth exists.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "frame_log.hpp"
#include "frame_source.hpp"
#include "metrics_report.hpp"
#include "top_view_plot.hpp"
#include "trajectory_io.hpp"
#include "vo/stereo_odometry.hpp"

namespace {

using namespace ravon;

// A progress bar on a terminal; in a log, a line every tenth of the run.
void progress(std::size_t done, std::size_t total, double last_ms) {
  static const bool terminal = isatty(STDERR_FILENO) != 0;
  if (!terminal) {
    if (total >= 10 && done % (total / 10) != 0 && done != total) return;
    std::fprintf(stderr, "%zu/%zu frames, last %.2f ms\n", done, total, last_ms);
    return;
  }
  const int width = 40;
  const int filled = total > 0 ? static_cast<int>(width * done / total) : 0;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu  %6.2f ms",
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done, total, last_ms);
  std::fflush(stderr);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Stereo visual odometry on the simulated world (the default), a KITTI sequence or an ASL recording."};
  std::string kitti_dir, asl_dir, sim_scenario, output_dir = "ravon-vo-out";
  double disturbers = 0;
  int threads = 1;
  std::size_t max_frames = 0;
  auto* kitti =
      app.add_option("--kitti", kitti_dir,
                     "KITTI sequence folder (image_0, image_1, calib.txt, times.txt; ground truth from "
                     "../../poses/NN.txt when present)")
          ->check(CLI::ExistingDirectory);
  auto* asl = app.add_option("--asl", asl_dir, "ASL/EuRoC folder (mav0/cam0, mav0/cam1, ...)")
                  ->check(CLI::ExistingDirectory);
  auto* sim = app.add_option("--sim", sim_scenario, "simulated scenario: track20, loop, stop, slip")
                  ->expected(0, 1)
                  ->default_str("track20");
  kitti->excludes(asl)->excludes(sim);
  asl->excludes(sim);
  app.add_option("--disturbers", disturbers, "simulator: share of the image covered by disturbers (0..1)")
      ->capture_default_str();
  app.add_option("--output", output_dir, "folder for trajectory.tum, trajectory.kitti, frames.csv")
      ->capture_default_str();
  app.add_option("--threads", threads, "OpenCV threads: 1 or 2")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  app.add_option("--max-frames", max_frames, "stop after this many frames (0: all)");
  CLI11_PARSE(app, argc, argv);
  cv::setNumThreads(threads);

  hal::Result<std::unique_ptr<apps::FrameSource>> source =
      !kitti_dir.empty() ? apps::open_dataset(kitti_dir)
      : !asl_dir.empty() ? apps::open_dataset(asl_dir)
                         : apps::open_simulation(sim_scenario.empty() ? "track20" : sim_scenario, disturbers);
  if (!source) {
    spdlog::error("{}", source.error().message);
    return 1;
  }
  apps::FrameSource& frames = **source;
  spdlog::info("{}: {} frames", frames.description(), frames.frame_count());

  auto odometry = vo::StereoOdometry::create(frames.calibration());
  if (!odometry) {
    spdlog::error("{}", odometry.error().message);
    return 1;
  }
  std::error_code ec;
  std::filesystem::create_directories(output_dir, ec);
  if (ec) {
    spdlog::error("{}: cannot create the folder: {}", output_dir, ec.message());
    return 1;
  }
  const std::filesystem::path out(output_dir);
  auto log = apps::FrameLog::open(out / "frames.csv");
  if (!log) {
    spdlog::error("{}", log.error().message);
    return 1;
  }

  const bool camera_truth = frames.truth_frame() == apps::TruthFrame::kLeftCamera;
  std::vector<std::int64_t> stamps;
  eval::Trajectory estimate, truth, estimate_with_truth;
  std::vector<double> step_ms;
  int failures = 0;
  const std::size_t total =
      max_frames > 0 ? std::min(max_frames, frames.frame_count()) : frames.frame_count();
  for (std::size_t n = 0; n < total; ++n) {
    auto frame = frames.next();
    if (!frame) {
      if (frame.error().code == hal::ErrorCode::kEndOfStream) break;
      std::fprintf(stderr, "\n");
      spdlog::error("frame {}: {}", n, frame.error().message);
      return 1;
    }
    const vo::StepResult result = odometry->step(frame->stereo);
    const vo::FrameReport& report = odometry->report();
    if (!result.ok) {
      ++failures;
      if (n > 0) spdlog::debug("frame {}: {}", n, vo::to_string(result.failure));
    }
    step_ms.push_back(report.times.total_ms);
    log->write(frame->t_ns, report);
    stamps.push_back(frame->t_ns);
    const Eigen::Isometry3d pose = camera_truth ? result.camera_pose : result.vehicle_pose;
    estimate.push_back(pose);
    if (frame->truth) {
      truth.push_back(*frame->truth);
      estimate_with_truth.push_back(pose);
    }
    progress(n + 1, total, report.times.total_ms);
  }
  if (isatty(STDERR_FILENO) != 0) std::fprintf(stderr, "\n");

  for (const auto& status : {eval::write_tum(out / "trajectory.tum", stamps, estimate),
                             eval::write_kitti(out / "trajectory.kitti", estimate)}) {
    if (!status) {
      spdlog::error("{}", status.error().message);
      return 1;
    }
  }
  std::printf("frames %zu, failures %d, median %.2f ms per frame on %d thread%s\n", estimate.size(), failures,
              median(step_ms), threads, threads == 1 ? "" : "s");
  std::printf("trajectory: %s (%s frame)\n", (out / "trajectory.tum").c_str(),
              camera_truth ? "left camera" : "vehicle");
  if (truth.size() >= 2) {
    std::printf("%s", eval::format_metrics(eval::evaluate(estimate_with_truth, truth)).c_str());
    if (auto ok =
            eval::write_top_view(out / "top_view.png", estimate_with_truth, truth, frames.description());
        !ok) {
      spdlog::warn("{}", ok.error().message);
    }
    (void)eval::write_kitti(out / "groundtruth.kitti", truth);
  } else {
    std::printf("no ground truth: no metrics\n");
  }
  return log->good() ? 0 : 1;
}
