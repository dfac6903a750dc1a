#include "frame_log.hpp"

#include <cstdio>
#include <numbers>

#include "timesync/lookup_status.hpp"

namespace ravon::apps {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

hal::Result<FrameLog> FrameLog::open(const std::filesystem::path& file) {
  FrameLog log;
  log.out_.open(file);
  if (!log.out_) return hal::make_error(hal::ErrorCode::kIo, file.string() + ": cannot open for writing");
  log.out_
      << "sequence,t_s,ok,failure,new_keyframe,features,tracked,stereo_matched,inliers,hypotheses_scored,"
         "reprojection_rms_px,disparity_offset_px,rectify_ms,pyramid_ms,track_ms,stereo_ms,ransac_ms,"
         "refine_ms,detect_ms,total_ms,camera_lost,vo_restarted,tracked_across_gap,clock_step,odometry,"
         "prior_distrusted,filter_overruled,wrong_flow,device_ticks,window_active,window_frames,"
         "window_tracks,window_observations,wheel_factors,wheel_factor,wheel_weight,window_iterations,"
         "window_ms,receive_to_pose_ms,head,pan_deg,tilt_deg\n";
  return log;
}

void FrameLog::write(const PoseRecord& record) {
  char line[896];
  const vo::FrameReport& r = record.report;
  const auto& t = r.times;
  const vo::WindowReport& w = r.window;
  std::snprintf(
      line, sizeof line,
      "%llu,%.6f,%d,\"%s\",%d,%d,%d,%d,%d,%d,%.4f,%.4f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%d,%d,%d,%d,"
      "\"%s\",%d,%d,%d,%llu,%d,%d,%d,%d,%d,%d,%.4f,%d,%.3f,%.3f,",
      static_cast<unsigned long long>(record.index), static_cast<double>(record.t_ns) * 1e-9,
      record.vo_ok ? 1 : 0, record.camera_lost ? "camera lost" : vo::to_string(r.failure),
      r.new_keyframe ? 1 : 0, r.features, r.tracked, r.stereo_matched, r.inliers, r.hypotheses_scored,
      r.reprojection_rms_px, r.disparity_offset_px, t.rectify_ms, t.pyramid_ms, t.track_ms, t.stereo_ms,
      t.ransac_ms, t.refine_ms, t.detect_ms, t.total_ms, record.camera_lost ? 1 : 0,
      record.vo_restarted ? 1 : 0, record.tracked_across_gap ? 1 : 0, record.clock_step ? 1 : 0,
      record.odometry.vision_only() ? odometry_input::to_string(record.odometry.reason) : "ok",
      r.prior_distrusted ? 1 : 0, r.filter_overruled ? 1 : 0, record.wrong_flow,
      static_cast<unsigned long long>(record.device_ticks), w.active ? 1 : 0, w.frames, w.landmarks,
      w.observations, w.wheel_factors, w.wheel_factor ? 1 : 0, w.wheel_weight, w.iterations, w.solve_ms,
      static_cast<double>(record.ingest_to_pose_ns) * 1e-6);
  out_ << line;
  if (!record.head) {
    out_ << "\"fixed\",,\n";
    return;
  }
  std::snprintf(line, sizeof line, "\"%s\",%.4f,%.4f\n", timesync::to_string(record.head->status),
                record.head->pan_rad * kDegPerRad, record.head->tilt_rad * kDegPerRad);
  out_ << line;
}

bool FrameLog::close() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  return ok && static_cast<bool>(out_);
}

}  // namespace ravon::apps
