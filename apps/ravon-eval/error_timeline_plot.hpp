#pragma once
// Each pose's translation and rotation error over the run, two panels drawn by gnuplot (as evo's APE plot).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hal/result.hpp"
#include "trajectory_metrics.hpp"

namespace ravon::eval {

// Pose i of `estimate` pairs with pose i of `truth`, at t_ns[i] when given (TUM: the x axis is seconds since
// the first pose), else at frame i (KITTI). Writes <stem>.csv and <stem>.gp beside `png`, then runs gnuplot.
hal::Status write_error_timeline(const std::filesystem::path& png, const Trajectory& estimate,
                                 const Trajectory& truth, const std::vector<std::int64_t>& t_ns,
                                 const std::string& title);

}  // namespace ravon::eval
