#pragma once
// A top view of an estimated trajectory against a reference (the ground truth, or on a live run the wheel
// odometry), drawn by gnuplot.
#include <filesystem>
#include <string>

#include "hal/result.hpp"
#include "trajectory_metrics.hpp"

namespace ravon::eval {

// Both trajectories anchored at the identity, seen from above (top_view_axes), in metres at equal scale.
// An empty reference draws the estimate alone. Writes the points as <stem>.csv and the gnuplot script as
// <stem>.gp beside `file` (the PNG), then runs gnuplot; without gnuplot on PATH it writes the CSV and the
// script, warns once and succeeds.
hal::Status write_top_view(const std::filesystem::path& file, const Trajectory& estimate,
                           const Trajectory& reference, const std::string& title,
                           const std::string& reference_label = "ground truth");

}  // namespace ravon::eval
