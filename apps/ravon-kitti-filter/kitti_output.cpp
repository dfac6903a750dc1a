#include "kitti_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "trajectory_io.hpp"

namespace ravon::kitti_filter {

using eval::FilterMode;
using eval::modes_of;

namespace {

constexpr const char* kHeader =
    "odometry,odometry_seed,paste_seed,coverage_target,coverage_measured,mode,frames,path_m,end_drift_"
    "percent,"
    "ate_m,rpe1_percent,failures,distrusted_frames,overruled_frames,wrong_flow_recall,wrong_flow_precision,"
    "scored_tracks,"
    "truly_wrong_tracks,rejected_tracks,rejected_on_paste,inliers_on_paste,estimator";

const CellResult* find(const std::vector<CellResult>& cells, double coverage, vo::Estimator estimator) {
  for (const CellResult& c : cells) {
    if (c.estimator == estimator && std::abs(c.coverage_target - coverage) < 1e-9) return &c;
  }
  return nullptr;
}

}  // namespace

std::string describe_odometry(const DerivedOdometry& odometry) {
  const DerivedOdometryOptions& o = odometry.options();
  char line[384];
  std::snprintf(
      line, sizeof line,
      "wheel odometry DERIVED from the KITTI ground truth (planar): seed %llu, scale error %+.1f %%, "
      "yaw-rate noise %.3f rad/s per sample, encoder tick %.1f mm, %.0f Hz, time offset %.1f ms",
      static_cast<unsigned long long>(o.seed), 100 * o.scale_error, o.yaw_rate_sigma_rad_s, 1000 * o.tick_m,
      o.rate_hz, 1000 * odometry.time_offset_s());
  return line;
}

std::optional<Bar> bar(const std::vector<CellResult>& cells, vo::Estimator estimator) {
  const CellResult* clean = find(cells, 0, estimator);
  const CellResult* pasted = find(cells, 0.25, estimator);
  if (!clean || !pasted) return std::nullopt;
  return Bar{clean->on.end_drift_percent, pasted->on.end_drift_percent};
}

void print_table(std::ostream& out, const KittiFilterRun& run, const std::vector<CellResult>& cells) {
  out << describe_odometry(run.odometry()) << '\n';
  char line[512];
  std::snprintf(line, sizeof line, "%5s %5s %-6s %-9s %6s %7s %7s %7s %5s %6s %6s %7s %7s %7s %7s\n", "cov%",
                "meas%", "mode", "estimator", "frames", "drift%", "ATE_m", "RPE1%", "fails", "distr", "overr",
                "recall", "precis", "wrong", "leaked");
  out << line;
  for (const CellResult& c : cells) {
    for (const auto& [mode, m] : modes_of(c)) {
      // Without patches there is nothing to score.
      char recall[16] = "-", precision[16] = "-";
      if (c.coverage_measured > 0) {
        std::snprintf(recall, sizeof recall, "%.3f", m->recall());
        std::snprintf(precision, sizeof precision, "%.3f", m->precision());
      }
      std::snprintf(
          line, sizeof line, "%5.0f %5.1f %-6s %-9s %6d %7.3f %7.3f %7.3f %5d %6d %6d %7s %7s %7ld %7ld\n",
          100 * c.coverage_target, 100 * c.coverage_measured, to_string(mode), vo::to_string(c.estimator),
          m->frames, m->end_drift_percent, m->ate_m, m->rpe1_percent, m->failures, m->distrusted_frames,
          m->overruled_frames, recall, precision, m->truly_wrong, m->inliers_on_paste);
      out << line;
    }
  }
  out << "recall/precision against the paste mask: filter on = the odometry gate's wrong-flow verdicts, "
         "filter "
         "off = RANSAC's outliers; a rejection off the patches counts as wrong. wrong = tracks on a patch "
         "moving "
         ">2 px off the ego flow; leaked = tracks on a patch the pose used.\n";
  if (std::ranges::any_of(cells, [](const CellResult& c) { return c.oracle.has_value(); })) {
    out << "oracle: a control, not a filter: the filter-on prediction with the gate replaced by the paste "
           "mask (every track starting or ending on a patch dropped, no overrule).\n";
  }
  for (const vo::Estimator estimator : {vo::Estimator::kTwoFrame, vo::Estimator::kWindow}) {
    if (const auto b = bar(cells, estimator)) {
      std::snprintf(
          line, sizeof line,
          "bar (%s, filter on, 25 %% pasted within 1.5 x its 0 %% drift): %.3f %% vs %.3f %% = %.2f "
          "x: %s\n",
          vo::to_string(estimator), b->drift_percent, b->clean_drift_percent, b->ratio(),
          b->met() ? "met" : "NOT met");
      out << line;
    }
  }
}

hal::Status write_csv(const std::string& path, const KittiFilterRun& run,
                      const std::vector<CellResult>& cells) {
  std::ofstream file(path);
  if (!file) return hal::make_error(hal::ErrorCode::kIo, "cannot open " + path + " for writing");
  file << kHeader << '\n';
  const auto row = [&](const CellResult& c, FilterMode mode, const ModeResult& m) {
    char buffer[512];
    std::snprintf(
        buffer, sizeof buffer,
        "derived_from_ground_truth,%llu,%llu,%.2f,%.4f,%s,%d,%.2f,%.4f,%.4f,%.4f,%d,%d,%d,%.4f,%.4f,%ld,%ld,"
        "%ld,%ld,%ld,%s",
        static_cast<unsigned long long>(run.options().odometry.seed),
        static_cast<unsigned long long>(run.options().paste.seed), c.coverage_target, c.coverage_measured,
        to_string(mode), m.frames, m.path_length_m, m.end_drift_percent, m.ate_m, m.rpe1_percent, m.failures,
        m.distrusted_frames, m.overruled_frames, m.recall(), m.precision(), m.scored_tracks, m.truly_wrong,
        m.rejected, m.rejected_on_paste, m.inliers_on_paste, vo::to_string(c.estimator));
    return std::string(buffer);
  };
  for (const CellResult& c : cells) {
    for (const auto& [mode, m] : modes_of(c)) file << row(c, mode, *m) << '\n';
  }
  if (!file.flush()) return hal::make_error(hal::ErrorCode::kIo, "writing " + path + " failed");
  return {};
}

hal::Status write_frame_log(const std::string& path, const std::vector<CellResult>& cells) {
  std::ofstream file(path);
  if (!file) return hal::make_error(hal::ErrorCode::kIo, "cannot open " + path + " for writing");
  file
      << "coverage_target,mode,frame,ok,new_keyframe,distrusted,overruled,stereo_matched,inliers,truly_wrong,"
         "wrong_rejected,rejected,rejected_on_paste,inliers_on_paste,gate_consistent,gate_wrong,gate_refined,"
         "rejected_consensus,consensus_cells,step_translation_error_mm,step_rotation_error_deg,prior_"
         "translation_error_mm,prior_rotation_error_deg,estimator\n";
  for (const CellResult& c : cells) {
    for (const FrameRow& f : c.frame_log) {
      char buffer[384];
      std::snprintf(buffer, sizeof buffer,
                    "%.2f,%s,%zu,%d,%d,%d,%d,%d,%d,%ld,%ld,%ld,%ld,%ld,%d,%d,%d,%d,%d,%s,%s,%s",
                    c.coverage_target, to_string(f.mode), f.frame, f.ok, f.new_keyframe, f.distrusted,
                    f.overruled, f.stereo_matched, f.inliers, f.truly_wrong, f.wrong_rejected, f.rejected,
                    f.rejected_on_paste, f.inliers_on_paste, f.consistent, f.wrong, f.refined,
                    f.rejected_consensus, f.consensus_cells, eval::motion_error_fields(f.step).c_str(),
                    eval::motion_error_fields(f.prior).c_str(), vo::to_string(c.estimator));
      file << buffer << '\n';
    }
  }
  if (!file.flush()) return hal::make_error(hal::ErrorCode::kIo, "writing " + path + " failed");
  return {};
}

hal::Status write_odometry_csv(const std::string& path, const KittiFilterRun& run) {
  std::ofstream file(path);
  if (!file) return hal::make_error(hal::ErrorCode::kIo, "cannot open " + path + " for writing");
  file
      << "# " << describe_odometry(run.odometry()) << '\n'
      << "from_frame,to_frame,from_ns,to_ns,forward_m,left_m,yaw_rad,var_forward,var_left,var_yaw,interval_s,"
         "age_s\n";
  for (std::size_t i = 0; i < run.deltas().size(); ++i) {
    const vo::OdometryDelta& d = run.deltas()[i];
    char buffer[384];
    std::snprintf(buffer, sizeof buffer, "%zu,%zu,%lld,%lld,%.6f,%.6f,%.7f,%.6g,%.6g,%.6g,%.4f,%.4f", i,
                  i + 1, static_cast<long long>(run.stamps_ns()[i]),
                  static_cast<long long>(run.stamps_ns()[i + 1]), d.forward_m, d.left_m, d.yaw_rad,
                  d.covariance(0, 0), d.covariance(1, 1), d.covariance(2, 2), d.interval_s, d.age_s);
    file << buffer << '\n';
  }
  if (!file.flush()) return hal::make_error(hal::ErrorCode::kIo, "writing " + path + " failed");
  return {};
}

}  // namespace ravon::kitti_filter
