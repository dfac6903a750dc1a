#include "trajectory_error_plot.hpp"

#include <cstdio>

#include "plots/gnuplot.hpp"
#include "plots/script.hpp"
#include "plots/text_file.hpp"
#include "top_view_axes.hpp"

namespace ravon::eval {
namespace {

// `est` and `gt` anchored at their first pose.
std::string trajectory_error_csv(const Trajectory& est, const Trajectory& gt, const TopViewAxes& axes) {
  const std::string h = axes.name(axes.horizontal), v = axes.name(axes.vertical);
  std::string csv =
      "estimate_" + h + "_m,estimate_" + v + "_m,truth_" + h + "_m,truth_" + v + "_m,translation_error_m\n";
  const std::vector<MotionError> errors = pose_errors(est, gt);
  for (std::size_t i = 0; i < errors.size(); ++i) {
    char row[160];
    std::snprintf(row, sizeof row, "%.4f,%.4f,%.4f,%.4f,%.5f\n", est[i].translation()[axes.horizontal],
                  est[i].translation()[axes.vertical], gt[i].translation()[axes.horizontal],
                  gt[i].translation()[axes.vertical], errors[i].translation_m);
    csv += row;
  }
  return csv;
}

std::string trajectory_error_script(const std::filesystem::path& png, const std::string& title,
                                    const TopViewAxes& axes, const TopViewWindow& window) {
  const std::string h = axes.name(axes.horizontal), v = axes.name(axes.vertical);
  const std::string csv = plots::string_literal(plots::sibling(png.filename(), ".csv").string());
  return plots::script_preamble(png, 900, 800) + "set title " + plots::string_literal(title) + "\n" +
         top_view_axes_script(axes, window) +
         "set cblabel 'error [m]'\n"
         "set palette defined (0 '#30123b', 1 '#4686fb', 2 '#1be5b5', 3 '#a4fc3c', 4 '#fb7e21', 5 "
         "'#7a0403')\n"
         "plot " +
         csv + " using 'truth_" + h + "_m':'truth_" + v +
         "_m' with lines lw 1 dt 2 lc rgb 'gray40' title 'ground truth', \\\n     " + csv +
         " using 'estimate_" + h + "_m':'estimate_" + v +
         "_m':'translation_error_m' with lines lw 3 lc palette title 'estimate, coloured by its translation "
         "error'\n";
}

}  // namespace

hal::Status write_trajectory_error(const std::filesystem::path& png, const Trajectory& estimate,
                                   const Trajectory& truth, const std::string& title) {
  if (truth.empty() || estimate.empty()) {
    return hal::make_error(hal::ErrorCode::kInvalidData, png.string() + ": no poses to draw");
  }
  const Trajectory est = anchored_at_start(estimate), gt = anchored_at_start(truth);
  const TopViewAxes axes = top_view_axes(gt);
  if (auto csv = plots::write_text_file(plots::sibling(png, ".csv"), trajectory_error_csv(est, gt, axes));
      !csv) {
    return csv;
  }
  return plots::render(plots::sibling(png, ".gp"),
                       trajectory_error_script(png, title, axes, top_view_window(est, gt, axes)));
}

}  // namespace ravon::eval
