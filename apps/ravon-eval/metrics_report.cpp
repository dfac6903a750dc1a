#include "metrics_report.hpp"

#include <cstdio>

namespace ravon::eval {

std::string format_metrics(const TrajectoryMetrics& m) {
  char text[1024];
  std::snprintf(text, sizeof text,
                "frames %d, path %.2f m\n"
                "end-point drift  %.3f m = %.3f %% of the path\n"
                "ATE RMSE         %.3f m (mean deviation %.3f m)\n"
                "RPE 1 frame      %.4f m, %.3f %%, %.4f deg (%d pairs)\n"
                "RPE 10 frames    %.4f m, %.3f %%, %.4f deg (%d pairs)\n",
                m.frames, m.path_length_m, m.end_drift_m, m.end_drift_percent, m.ate_rmse_m,
                m.mean_deviation_m, m.rpe1.translation_m, m.rpe1.translation_percent, m.rpe1.rotation_deg,
                m.rpe1.pairs, m.rpe10.translation_m, m.rpe10.translation_percent, m.rpe10.rotation_deg,
                m.rpe10.pairs);
  std::string out = text;
  if (m.kitti_segments) {
    std::snprintf(text, sizeof text, "KITTI segments   %.3f %%, %.5f deg/m (%d segments of 100-800 m)\n",
                  m.kitti_segments->translation_percent, m.kitti_segments->rotation_deg_per_m,
                  m.kitti_segments->segments);
    out += text;
  } else {
    out += "KITTI segments   none (the run holds no 100 m segment)\n";
  }
  return out;
}

}  // namespace ravon::eval
