#include "error_timeline_plot.hpp"

#include <cstdio>

#include "plots/gnuplot.hpp"
#include "plots/script.hpp"
#include "plots/text_file.hpp"

namespace ravon::eval {
namespace {

// `timed`: t_ns holds a time for every pose.
std::string error_timeline_csv(const std::vector<MotionError>& errors, const std::vector<std::int64_t>& t_ns,
                               bool timed) {
  std::string csv = std::string(timed ? "time_s" : "frame") + ",translation_error_m,rotation_error_deg\n";
  for (std::size_t i = 0; i < errors.size(); ++i) {
    char row[128];
    if (timed) {
      std::snprintf(row, sizeof row, "%.6f,%.5f,%.5f\n", 1e-9 * static_cast<double>(t_ns[i] - t_ns[0]),
                    errors[i].translation_m, errors[i].rotation_deg);
    } else {
      std::snprintf(row, sizeof row, "%zu,%.5f,%.5f\n", i, errors[i].translation_m, errors[i].rotation_deg);
    }
    csv += row;
  }
  return csv;
}

std::string error_timeline_script(const std::filesystem::path& png, const std::string& title, bool timed) {
  const std::string csv = plots::string_literal(plots::sibling(png.filename(), ".csv").string());
  const std::string x = timed ? "time_s" : "frame";
  return plots::script_preamble(png, 1000, 700) + "set multiplot layout 2,1 title " +
         plots::string_literal(
             title + ": error of each pose against the ground truth (both anchored at their first pose)") +
         "\n"
         "set grid\n"
         "unset key\n"
         "set lmargin 12  # the panels' axes line up\n"
         "set xlabel " +
         (timed ? "'time [s]'" : "'frame'") +
         "\n"
         "set ylabel 'translation error [m]'\n"
         "plot " +
         csv + " using '" + x +
         "':'translation_error_m' with lines lw 2 lc rgb '#0072b2'\n"
         "set ylabel 'rotation error [deg]'\n"
         "plot " +
         csv + " using '" + x +
         "':'rotation_error_deg' with lines lw 2 lc rgb '#d55e00'\n"
         "unset multiplot\n";
}

}  // namespace

hal::Status write_error_timeline(const std::filesystem::path& png, const Trajectory& estimate,
                                 const Trajectory& truth, const std::vector<std::int64_t>& t_ns,
                                 const std::string& title) {
  const std::vector<MotionError> errors = pose_errors(estimate, truth);
  if (errors.empty())
    return hal::make_error(hal::ErrorCode::kInvalidData, png.string() + ": no poses to draw");
  const bool timed = t_ns.size() >= errors.size();
  if (auto csv = plots::write_text_file(plots::sibling(png, ".csv"), error_timeline_csv(errors, t_ns, timed));
      !csv) {
    return csv;
  }
  return plots::render(plots::sibling(png, ".gp"), error_timeline_script(png, title, timed));
}

}  // namespace ravon::eval
