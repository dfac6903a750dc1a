#include "sweep_output.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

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
    "estimator";

std::string row(const CellResult& c, FilterMode mode, const ModeResult& m) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "%s,%llu,%.2f,%.3f,%s,%d,%.2f,%.3f,%.3f,%d,%.4f,%.4f,%ld,%ld,%d,%d,%d,%d,%d,%d,%d,%.1f,%s",
                mocks::sim::to_string(c.options.scenario), static_cast<unsigned long long>(c.options.seed),
                c.options.coverage, c.measured_coverage, to_string(mode), m.frames, m.path_length_m,
                m.end_drift_percent, m.ate_m, m.failures, m.recall(), m.precision(), m.truly_wrong,
                m.rejected, m.slip_frames, m.slip_frames_flagged, m.distrusted_frames, m.stuck_frames,
                m.stuck_frames_flagged, m.overruled_frames, m.bridged_frames, m.median_step_ms,
                vo::to_string(c.options.estimator));
  return buffer;
}

}  // namespace

void print_table(std::ostream& out, const std::vector<CellResult>& cells) {
  char line[512];
  std::snprintf(line, sizeof line, "%-8s %5s %5s %-6s %-9s %6s %7s %7s %5s %5s %5s %7s %7s %8s %8s %6s\n",
                "scenario", "cov%", "meas%", "mode", "estimator", "frames", "drift%", "ATE_m", "fails",
                "overr", "bridg", "recall", "precis", "slipfr", "flagged", "ms");
  out << line;
  for (const CellResult& c : cells) {
    for (const auto& [mode, m] : modes_of(c)) {
      std::snprintf(line, sizeof line,
                    "%-8s %5.0f %5.1f %-6s %-9s %6d %7.2f %7.3f %5d %5d %5d %7.3f %7.3f %8d %8d %6.1f\n",
                    mocks::sim::to_string(c.options.scenario), 100 * c.options.coverage,
                    100 * c.measured_coverage, to_string(mode), vo::to_string(c.options.estimator), m->frames,
                    m->end_drift_percent, m->ate_m, m->failures, m->overruled_frames, m->bridged_frames,
                    m->recall(), m->precision(), m->slip_frames, m->slip_frames_flagged, m->median_step_ms);
      out << line;
    }
  }
  out << "recall/precision: filter on = the odometry gate's wrong-flow verdicts; filter off = RANSAC's "
         "outliers.\noverr: filter-on steps whose vision pose left the trusted odometry's uncertainty and "
         "was "
         "replaced by the gate's confirmed motion or the odometry; bridg: those where vision found no "
         "pose.\n";
  if (std::ranges::any_of(cells, [](const CellResult& c) { return c.oracle.has_value(); })) {
    out << "oracle: a control, not a filter: the filter-on prediction with the gate replaced by the "
           "simulator's disturber mask (every track starting or ending on a disturber dropped, no "
           "overrule).\n";
  }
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
          "rotation_error_deg,gate_consistent,gate_wrong,gate_refined,estimator\n";
  for (const CellResult& c : cells) {
    for (const FrameRow& f : c.frame_log) {
      char buffer[384];
      std::snprintf(buffer, sizeof buffer, "%s,%llu,%.2f,%s,%zu,%d,%d,%d,%d,%d,%d,%s,%s,%d,%d,%d,%s",
                    mocks::sim::to_string(c.options.scenario),
                    static_cast<unsigned long long>(c.options.seed), c.options.coverage, to_string(f.mode),
                    f.frame, f.ok, f.new_keyframe, f.distrusted, f.overruled, f.inliers,
                    f.truly_wrong_inliers, eval::motion_error_fields(f.step).c_str(),
                    eval::motion_error_fields(f.prior).c_str(), f.consistent, f.wrong, f.refined,
                    vo::to_string(c.options.estimator));
      file << buffer << '\n';
    }
  }
  if (!file.flush()) return tl::unexpected(hal::Error{hal::ErrorCode::kIo, "writing " + path + " failed"});
  return {};
}

hal::Status write_plot(const std::string& path, const std::vector<CellResult>& cells) {
  std::map<std::string, std::vector<const CellResult*>> by_scenario;
  // One panel per scenario and estimator.
  for (const CellResult& c : cells) {
    by_scenario[std::string(mocks::sim::to_string(c.options.scenario)) + " " +
                vo::to_string(c.options.estimator)]
        .push_back(&c);
  }
  constexpr int kPanelW = 520, kPanelH = 360, kLeft = 60, kBottom = 50, kTop = 30, kRight = 20;
  cv::Mat image(kPanelH, kPanelW * std::max<int>(1, static_cast<int>(by_scenario.size())), CV_8UC3,
                cv::Scalar(255, 255, 255));
  int panel = 0;
  for (const auto& [scenario, list] : by_scenario) {
    const int x0 = panel++ * kPanelW;
    double max_cov = 0, max_drift = 0;
    for (const CellResult* c : list) {
      max_cov = std::max(max_cov, 100 * c->options.coverage);
      for (const auto& [mode, m] : modes_of(*c)) max_drift = std::max(max_drift, m->end_drift_percent);
    }
    max_cov = std::max(max_cov, 1.0);
    max_drift = std::max(max_drift * 1.1, 0.5);
    const auto to_px = [&](double cov, double drift) {
      return cv::Point(x0 + kLeft + static_cast<int>(cov / max_cov * (kPanelW - kLeft - kRight)),
                       kPanelH - kBottom - static_cast<int>(drift / max_drift * (kPanelH - kBottom - kTop)));
    };
    cv::line(image, to_px(0, 0), to_px(max_cov, 0), cv::Scalar(0, 0, 0));
    cv::line(image, to_px(0, 0), to_px(0, max_drift), cv::Scalar(0, 0, 0));
    for (int k = 0; k <= 4; ++k) {
      char label[32];
      std::snprintf(label, sizeof label, "%.0f", max_cov * k / 4);
      cv::putText(image, label, to_px(max_cov * k / 4, 0) + cv::Point(-8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  cv::Scalar(0, 0, 0));
      std::snprintf(label, sizeof label, "%.2f", max_drift * k / 4);
      cv::putText(image, label, to_px(0, max_drift * k / 4) + cv::Point(-55, 4), cv::FONT_HERSHEY_SIMPLEX,
                  0.4, cv::Scalar(0, 0, 0));
    }
    cv::putText(image, scenario + ": end-point drift % vs disturber coverage %", cv::Point(x0 + 10, 18),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0));
    const std::pair<const char*, cv::Scalar> styles[] = {{"filter off", cv::Scalar(0, 0, 220)},
                                                         {"filter on", cv::Scalar(200, 80, 0)},
                                                         {"oracle", cv::Scalar(0, 160, 0)}};
    for (std::size_t k = 0; k < modes_of(*list.front()).size(); ++k) {
      const auto& [label, colour] = styles[k];
      std::vector<cv::Point> points;
      for (const CellResult* c : list) {
        const auto modes = modes_of(*c);
        if (k < modes.size())
          points.push_back(to_px(100 * c->options.coverage, modes[k].second->end_drift_percent));
      }
      cv::polylines(image, points, false, colour, 2, cv::LINE_AA);
      for (const auto& p : points) cv::circle(image, p, 3, colour, cv::FILLED);
      cv::putText(image, label, cv::Point(x0 + kPanelW - 120, kTop + 15 + 18 * static_cast<int>(k)),
                  cv::FONT_HERSHEY_SIMPLEX, 0.45, colour);
    }
  }
  if (!cv::imwrite(path, image))
    return tl::unexpected(hal::Error{hal::ErrorCode::kIo, "cannot write " + path});
  return {};
}

}  // namespace ravon::sweep
