#include "sweep_output.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "trajectory_io.hpp"

namespace ravon::sweep {

using eval::FilterMode;
using eval::modes_of;

namespace {

constexpr const char* kHeader =
    "scenario,seed,coverage_target,coverage_measured,mode,frames,path_m,end_drift_percent,ate_m,failures,"
    "wrong_flow_recall,wrong_flow_precision,truly_wrong_tracks,rejected_tracks,slip_frames,slip_frames_"
    "flagged,"
    "distrusted_frames,stuck_frames,stuck_frames_flagged,overruled_frames,bridged_frames,median_step_ms,"
    "estimator,head,head_lag_ms,head_lookup,head_missing_frames,ate_deg,rpe1_deg";

std::string row(const CellResult& c, FilterMode mode, const ModeResult& m) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "%s,%llu,%.2f,%.3f,%s,%d,%.2f,%.3f,%.3f,%d,%.4f,%.4f,%ld,%ld,%d,%d,%d,%d,%d,%d,%d,%.1f,%s,%s,"
                "%.1f,%s,%d,%.4f,%.4f",
                mocks::sim::to_string(c.options.scenario), static_cast<unsigned long long>(c.options.seed),
                c.options.coverage, c.measured_coverage, to_string(mode), m.frames, m.path_length_m,
                m.end_drift_percent, m.ate_m, m.failures, m.recall(), m.precision(), m.truly_wrong,
                m.rejected, m.slip_frames, m.slip_frames_flagged, m.distrusted_frames, m.stuck_frames,
                m.stuck_frames_flagged, m.overruled_frames, m.bridged_frames, m.median_step_ms,
                vo::to_string(c.options.estimator), mocks::sim::to_string(c.options.head.profile),
                static_cast<double>(c.options.head.stamp_lag_ns) * 1e-6, to_string(c.options.head_lookup),
                m.head_missing_frames, m.ate_deg, m.rpe1_deg);
  return buffer;
}

// "fixed", or the profile, the stamp lag and the lookup: "sinusoid+5ms/last".
std::string head_label(const RunOptions& options) {
  if (options.head.profile == mocks::sim::HeadProfile::kFixed) return "fixed";
  char label[64];
  std::snprintf(label, sizeof label, "%s+%.0fms%s", mocks::sim::to_string(options.head.profile),
                static_cast<double>(options.head.stamp_lag_ns) * 1e-6,
                options.head_lookup == HeadLookup::kLastBefore ? "/last"
                : options.head_lookup == HeadLookup::kTruth    ? "/truth"
                                                               : "");
  return label;
}

}  // namespace

void print_table(std::ostream& out, const std::vector<CellResult>& cells) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%-8s %5s %5s %-6s %-9s %-14s %6s %7s %7s %6s %5s %5s %5s %7s %7s %8s %8s %6s\n", "scenario",
                "cov%", "meas%", "mode", "estimator", "head", "frames", "drift%", "ATE_m", "ATEdeg", "fails",
                "overr", "bridg", "recall", "precis", "slipfr", "flagged", "ms");
  out << line;
  for (const CellResult& c : cells) {
    for (const auto& [mode, m] : modes_of(c)) {
      std::snprintf(
          line, sizeof line,
          "%-8s %5.0f %5.1f %-6s %-9s %-14s %6d %7.2f %7.3f %6.3f %5d %5d %5d %7.3f %7.3f %8d %8d %6.1f\n",
          mocks::sim::to_string(c.options.scenario), 100 * c.options.coverage, 100 * c.measured_coverage,
          to_string(mode), vo::to_string(c.options.estimator), head_label(c.options).c_str(), m->frames,
          m->end_drift_percent, m->ate_m, m->ate_deg, m->failures, m->overruled_frames, m->bridged_frames,
          m->recall(), m->precision(), m->slip_frames, m->slip_frames_flagged, m->median_step_ms);
      out << line;
    }
  }
  out << "recall/precision: filter on = the odometry gate's wrong-flow verdicts; filter off = RANSAC's "
         "outliers.\noverr: filter-on steps whose vision pose left the trusted odometry's uncertainty and "
         "was "
         "replaced by the gate's confirmed motion or the odometry; bridg: those where vision found no "
         "pose.\n";
  if (std::ranges::any_of(cells, [](const CellResult& c) {
        return c.options.head.profile != mocks::sim::HeadProfile::kFixed;
      })) {
    out << "head: the cameras' pan/tilt profile, the unit's stamp lag on purpose, and /last where each "
           "frame's "
           "extrinsics came from the unit's last sample before the exposure instead of interpolation at its "
           "middle.\n";
  }
  if (std::ranges::any_of(cells, [](const CellResult& c) { return c.oracle.has_value(); })) {
    out << "oracle: a control, not a filter: the filter-on prediction with the gate replaced by the "
           "simulator's disturber mask (every track starting or ending on a disturber dropped, no "
           "overrule).\n";
  }
}

void print_map_table(std::ostream& out, const std::vector<CellResult>& cells) {
  char line[512];
  std::snprintf(line, sizeof line, "%-8s %5s %-9s %-8s %8s %7s %7s %7s %7s %7s %7s %6s %7s %7s\n", "scenario",
                "cov%", "estimator", "masking", "scored", "obst", "precis", "recall", "prec1", "recall1",
                "checks", "ghost%", "updates", "ms");
  out << "\nlocal map, against the simulator's obstacles within 10 m of the path:\n" << line;
  for (const CellResult& c : cells) {
    for (const auto& [masking, m] : {std::pair{"on", c.map}, std::pair{"off", c.map_unmasked}}) {
      if (!m) continue;
      std::snprintf(line, sizeof line,
                    "%-8s %5.0f %-9s %-8s %8ld %7ld %7.3f %7.3f %7.3f %7.3f %7ld %6.2f %7d %7.1f\n",
                    mocks::sim::to_string(c.options.scenario), 100 * c.options.coverage,
                    vo::to_string(c.options.estimator), masking, m->scored_cells, m->true_obstacles,
                    m->precision(), m->recall(), m->tolerant_precision(), m->tolerant_recall(),
                    m->ghost_checks, 100 * m->ghost_share(), m->updates, m->median_update_ms);
      out << line;
    }
  }
  out << "prec1/recall1: with one cell of tolerance. ghost%: of the cells a disturber covered in view, those "
         "still occupied 2 s after it left them.\n";
}

hal::Status write_csv(const std::string& path, const std::vector<CellResult>& cells) {
  std::ofstream file(path);
  if (!file) return tl::unexpected(hal::Error{hal::ErrorCode::kIo, "cannot open " + path + " for writing"});
  file << kHeader << '\n';
  for (const CellResult& c : cells) {
    for (const auto& [mode, m] : modes_of(c)) file << row(c, mode, *m) << '\n';
  }
  if (!file.flush()) return tl::unexpected(hal::Error{hal::ErrorCode::kIo, "writing " + path + " failed"});
  return {};
}

hal::Status write_frame_log(const std::string& path, const std::vector<CellResult>& cells) {
  std::ofstream file(path);
  if (!file) return tl::unexpected(hal::Error{hal::ErrorCode::kIo, "cannot open " + path + " for writing"});
  file << "scenario,seed,coverage_target,mode,frame,ok,new_keyframe,distrusted,overruled,inliers,truly_wrong_"
          "inliers,step_translation_error_mm,step_rotation_error_deg,prior_translation_error_mm,prior_"
          "rotation_error_deg,gate_consistent,gate_wrong,gate_refined,estimator,disparity_offset_px\n";
  for (const CellResult& c : cells) {
    for (const FrameRow& f : c.frame_log) {
      char buffer[384];
      std::snprintf(buffer, sizeof buffer, "%s,%llu,%.2f,%s,%zu,%d,%d,%d,%d,%d,%d,%s,%s,%d,%d,%d,%s,%.4f",
                    mocks::sim::to_string(c.options.scenario),
                    static_cast<unsigned long long>(c.options.seed), c.options.coverage, to_string(f.mode),
                    f.frame, f.ok, f.new_keyframe, f.distrusted, f.overruled, f.inliers,
                    f.truly_wrong_inliers, eval::motion_error_fields(f.step).c_str(),
                    eval::motion_error_fields(f.prior).c_str(), f.consistent, f.wrong, f.refined,
                    vo::to_string(c.options.estimator), f.disparity_offset_px);
      file << buffer << '\n';
    }
  }
  if (!file.flush()) return tl::unexpected(hal::Error{hal::ErrorCode::kIo, "writing " + path + " failed"});
  return {};
}

}  // namespace ravon::sweep
