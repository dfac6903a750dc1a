#include "status_text.hpp"

#include <algorithm>
#include <cstdio>

namespace ravon::apps {

std::array<std::string, 2> status_text(const PoseRecord& record, const StatusContext& context) {
  const vo::FrameReport& report = record.report;
  const int rejected = record.wrong_flow;
  const int kept = std::max(report.tracked - rejected, 0);
  char first[160];
  std::snprintf(first, sizeof first,
                "frame %llu  %.1f fps  tracks kept %d rejected %d  inliers %d  latency %.1f ms%s",
                static_cast<unsigned long long>(record.index), context.frames_per_second, kept, rejected,
                report.inliers, static_cast<double>(record.ingest_to_pose_ns) * 1e-6,
                context.paused ? "  PAUSED (space resumes, n steps, s saves)" : "");

  std::string state;
  if (context.estimator == vo::Estimator::kWindow) {
    state = report.window.active ? "window " + std::to_string(report.window.frames) + " frames, " +
                                       std::to_string(report.window.landmarks) + " tracks"
                                 : std::string("window idle");
  } else {
    state = "two-frame";
  }
  if (record.camera_lost) {
    state += ", CAMERA LOST";
  } else if (!record.vo_ok) {
    state += ", vo failed";
  }
  std::string odometry = "odometry ";
  if (record.odometry.vision_only()) {
    odometry += std::string("none (") + odometry_input::to_string(record.odometry.reason) + "): vision only";
  } else if (report.prior_distrusted) {
    odometry += "distrusted";
  } else if (report.filter_overruled) {
    odometry += "overruled the vision";
  } else {
    odometry += "ok";
  }
  std::string time =
      context.time_health.empty() ? "time: no ntp check" : "ntp " + std::string(context.time_health);
  if (record.clock_step) time += ", CLOCK STEP";
  return {first, state + "  |  " + odometry + "  |  " + time};
}

double FrameRate::add(std::int64_t now_ns) {
  if (last_ns_ != 0) {
    const double period_s = static_cast<double>(now_ns - last_ns_) * 1e-9;
    mean_period_s_ = mean_period_s_ == 0 ? period_s : 0.9 * mean_period_s_ + 0.1 * period_s;
  }
  last_ns_ = now_ns;
  return mean_period_s_ > 0 ? 1.0 / mean_period_s_ : 0;
}

}  // namespace ravon::apps
