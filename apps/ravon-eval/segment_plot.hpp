#pragma once
// The relative pose error per segment length (the KITTI segment metric at each length), translation and
// rotation, two panels drawn by gnuplot.
#include <filesystem>
#include <string>

#include "hal/result.hpp"
#include "trajectory_metrics.hpp"

namespace ravon::eval {

// Pose i of `estimate` pairs with pose i of `truth`; the lengths are segment_lengths(path_length_m).
// Writes <stem>.csv and <stem>.gp beside `png`, then runs gnuplot. An error when the path holds no segment.
hal::Status write_segment_errors(const std::filesystem::path& png, const Trajectory& estimate,
                                 const Trajectory& truth, double path_length_m, const std::string& title);

}  // namespace ravon::eval
