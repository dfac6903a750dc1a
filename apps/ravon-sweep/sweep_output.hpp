#pragma once
// The sweep's table: printed and written as CSV (sweep_plot.hpp draws the CSV).
#include <ostream>
#include <string>
#include <vector>

#include "hal/result.hpp"
#include "sweep_run.hpp"

namespace ravon::sweep {

void print_table(std::ostream& out, const std::vector<CellResult>& cells);
// The local map's scores (RunOptions::map), masked and unmasked.
void print_map_table(std::ostream& out, const std::vector<CellResult>& cells);
hal::Status write_csv(const std::string& path, const std::vector<CellResult>& cells);
// Every step of every cell and mode: its motion error against the simulator, what the pose used, and the
// gate's verdicts (prior columns empty where the step had no odometry prior).
hal::Status write_frame_log(const std::string& path, const std::vector<CellResult>& cells);

}  // namespace ravon::sweep
