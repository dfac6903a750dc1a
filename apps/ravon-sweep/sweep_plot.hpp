#pragma once
// The sweep's plot, drawn by gnuplot from sweep.csv: end-point drift (%, log axis) against disturber
// coverage (%), one panel per scenario and estimator, one line per mode.
#include <filesystem>
#include <string>
#include <vector>

#include "filter_mode.hpp"
#include "hal/result.hpp"
#include "sweep_run.hpp"

namespace ravon::sweep {

// One panel: the rows of one scenario and estimator, the modes they hold in table order.
struct SweepPanel {
  std::string scenario, estimator;  // as the CSV spells them
  std::vector<eval::FilterMode> modes;
};
std::vector<SweepPanel> sweep_panels(const std::vector<CellResult>& cells);

// Draws `csv` (write_csv's columns, any number of seeds per coverage): every row as a point and, per mode,
// a line through the mean over the seeds at each coverage. Writes <stem>.gp and <stem>.png beside `csv`,
// then runs gnuplot (plots::render).
hal::Status write_plot(const std::filesystem::path& csv, const std::vector<SweepPanel>& panels);

}  // namespace ravon::sweep
