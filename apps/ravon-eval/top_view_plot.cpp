#include "top_view_plot.hpp"

#include <algorithm>
#include <cstdio>

#include "plots/gnuplot.hpp"
#include "plots/script.hpp"
#include "plots/text_file.hpp"
#include "top_view_axes.hpp"

namespace ravon::eval {
namespace {

// Row i of both trajectories side by side; the shorter one's fields are empty past its end.
std::string top_view_csv(const Trajectory& estimate, const Trajectory& reference, const TopViewAxes& axes) {
  const std::string h = axes.name(axes.horizontal), v = axes.name(axes.vertical);
  std::string csv = "estimate_" + h + "_m,estimate_" + v + "_m,reference_" + h + "_m,reference_" + v + "_m\n";
  const auto fields = [&](const Trajectory& t, std::size_t i) -> std::string {
    if (i >= t.size()) return ",";
    char text[64];
    std::snprintf(text, sizeof text, "%.4f,%.4f", t[i].translation()[axes.horizontal],
                  t[i].translation()[axes.vertical]);
    return text;
  };
  for (std::size_t i = 0; i < std::max(estimate.size(), reference.size()); ++i) {
    csv += fields(estimate, i) + "," + fields(reference, i) + "\n";
  }
  return csv;
}

std::string top_view_script(const std::filesystem::path& png, const std::string& title,
                            const std::string& reference_label, bool has_reference, const TopViewAxes& axes,
                            const TopViewWindow& window) {
  const std::string h = axes.name(axes.horizontal), v = axes.name(axes.vertical);
  const std::string csv = plots::string_literal(plots::sibling(png.filename(), ".csv").string());
  std::string script = plots::script_preamble(png, 800, 800) + "set title " + plots::string_literal(title) +
                       "\n" + top_view_axes_script(axes, window) + "plot ";
  if (has_reference) {
    script += csv + " using 'reference_" + h + "_m':'reference_" + v +
              "_m' with lines lw 2 lc rgb '#009e73' title " + plots::string_literal(reference_label) +
              ", \\\n     ";
  }
  return script + csv + " using 'estimate_" + h + "_m':'estimate_" + v +
         "_m' with lines lw 2 lc rgb '#0072b2' title 'estimate'\n";
}

}  // namespace

hal::Status write_top_view(const std::filesystem::path& file, const Trajectory& estimate_in,
                           const Trajectory& reference_in, const std::string& title,
                           const std::string& reference_label) {
  const Trajectory estimate = anchored_at_start(estimate_in), reference = anchored_at_start(reference_in);
  const Trajectory& frame_source = reference.empty() ? estimate : reference;
  if (frame_source.empty())
    return hal::make_error(hal::ErrorCode::kInvalidData, "top view: no poses to draw");
  const TopViewAxes axes = top_view_axes(frame_source);
  if (auto csv =
          plots::write_text_file(plots::sibling(file, ".csv"), top_view_csv(estimate, reference, axes));
      !csv) {
    return csv;
  }
  return plots::render(plots::sibling(file, ".gp"),
                       top_view_script(file, title, reference_label, !reference.empty(), axes,
                                       top_view_window(estimate, reference, axes)));
}

}  // namespace ravon::eval
