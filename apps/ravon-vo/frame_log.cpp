#include "frame_log.hpp"

#include <cstdio>

namespace ravon::apps {

hal::Result<FrameLog> FrameLog::open(const std::filesystem::path& file) {
  FrameLog log;
  log.out_.open(file);
  if (!log.out_) return hal::make_error(hal::ErrorCode::kIo, file.string() + ": cannot open for writing");
  log.out_
      << "sequence,t_s,ok,failure,new_keyframe,features,tracked,stereo_matched,inliers,hypotheses_scored,"
         "reprojection_rms_px,disparity_offset_px,rectify_ms,pyramid_ms,track_ms,stereo_ms,ransac_ms,"
         "refine_ms,detect_ms,total_ms\n";
  return log;
}

void FrameLog::write(std::int64_t t_ns, const vo::FrameReport& r) {
  char line[512];
  const auto& t = r.times;
  std::snprintf(line, sizeof line,
                "%llu,%.6f,%d,\"%s\",%d,%d,%d,%d,%d,%d,%.4f,%.4f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n",
                static_cast<unsigned long long>(r.sequence), static_cast<double>(t_ns) * 1e-9, r.ok ? 1 : 0,
                vo::to_string(r.failure), r.new_keyframe ? 1 : 0, r.features, r.tracked, r.stereo_matched,
                r.inliers, r.hypotheses_scored, r.reprojection_rms_px, r.disparity_offset_px, t.rectify_ms,
                t.pyramid_ms, t.track_ms, t.stereo_ms, t.ransac_ms, t.refine_ms, t.detect_ms, t.total_ms);
  out_ << line;
}

}  // namespace ravon::apps
