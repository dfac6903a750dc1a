#include "sweep_plot.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "plots/gnuplot.hpp"
#include "plots/script.hpp"

namespace ravon::sweep {
namespace {

constexpr int kPanelWidth = 640, kPanelHeight = 480;

const char* mode_colour(eval::FilterMode mode) {
  switch (mode) {
    case eval::FilterMode::kOff:
      return "#d55e00";
    case eval::FilterMode::kOn:
      return "#0072b2";
    case eval::FilterMode::kOracle:
      return "#009e73";
  }
  return "black";
}

std::string block_name(std::size_t panel, eval::FilterMode mode) {
  return "$panel" + std::to_string(panel) + "_" + eval::to_string(mode);
}

// Copies one panel's rows of one mode out of the CSV into a datablock of (coverage %, drift %): filtering
// while plotting would leave gaps that break the lines, as the modes' rows interleave.
std::string table_of(const std::string& csv, std::size_t panel_index, const SweepPanel& panel,
                     eval::FilterMode mode) {
  return "set table " + block_name(panel_index, mode) + "\nplot " + csv +
         " using (100 * column('coverage_target')):(at_least_floor(column('end_drift_percent'))) with table "
         "if (strcol('scenario') eq " +
         plots::string_literal(panel.scenario) + " && strcol('estimator') eq " +
         plots::string_literal(panel.estimator) + " && strcol('mode') eq " +
         plots::string_literal(eval::to_string(mode)) + ")\nunset table\n";
}

std::string panel_plot(std::size_t panel_index, const SweepPanel& panel) {
  std::string plot = "set title " +
                     plots::string_literal(panel.scenario + ", " + panel.estimator + " estimator") +
                     "\nplot ";
  for (const eval::FilterMode mode : panel.modes) {
    const std::string block = block_name(panel_index, mode), colour = mode_colour(mode);
    const std::string title =
        mode == eval::FilterMode::kOracle ? "oracle" : std::string("filter ") + eval::to_string(mode);
    if (mode != panel.modes.front()) plot += ", \\\n     ";
    plot += block + " using 1:2 smooth unique with lines lw 2 lc rgb '" + colour + "' title '" + title +
            "', \\\n     " + block + " using 1:2 with points pt 7 ps 0.8 lc rgb '" + colour + "' notitle";
  }
  return plot + "\n";
}

}  // namespace

std::vector<SweepPanel> sweep_panels(const std::vector<CellResult>& cells) {
  std::map<std::pair<std::string, std::string>, std::set<eval::FilterMode>> modes;
  for (const CellResult& c : cells) {
    auto& panel = modes[{mocks::sim::to_string(c.options.scenario), vo::to_string(c.options.estimator)}];
    for (const auto& entry : eval::modes_of(c)) panel.insert(entry.first);
  }
  std::vector<SweepPanel> panels;
  for (const auto& [key, found] : modes) {
    panels.push_back({key.first, key.second, {found.begin(), found.end()}});
  }
  return panels;
}

hal::Status write_plot(const std::filesystem::path& csv_file, const std::vector<SweepPanel>& panels) {
  if (panels.empty())
    return hal::make_error(hal::ErrorCode::kInvalidData, csv_file.string() + ": nothing to plot");
  const std::filesystem::path png = plots::sibling(csv_file, ".png");
  const std::string csv = plots::string_literal(csv_file.filename().string());
  const std::size_t columns = std::min<std::size_t>(panels.size(), 2),
                    rows = (panels.size() + columns - 1) / columns;
  std::string script =
      plots::script_preamble(png, kPanelWidth * static_cast<int>(columns),
                             kPanelHeight * static_cast<int>(rows)) +
      "# A log axis cannot show 0: drift under 0.001 % (the CSV's resolution) is drawn at it.\n"
      "at_least_floor(d) = d > 0.001 ? d : 0.001\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    for (const eval::FilterMode mode : panels[p].modes) script += table_of(csv, p, panels[p], mode);
  }
  script +=
      "set datafile nocolumnheaders\n"
      "set datafile separator whitespace\n"
      "set multiplot layout " +
      std::to_string(rows) + "," + std::to_string(columns) +
      " title 'End-point drift against disturber coverage (points: each seed; lines: mean over the seeds)'\n"
      "set logscale y\n"
      "set grid xtics ytics mytics\n"
      "set key top left box opaque\n"
      "set xlabel 'disturber coverage (target) [%]'\n"
      "set ylabel 'end-point drift [% of the path]'\n";
  for (std::size_t p = 0; p < panels.size(); ++p) script += panel_plot(p, panels[p]);
  return plots::render(plots::sibling(csv_file, ".gp"), script + "unset multiplot\n");
}

}  // namespace ravon::sweep
