#pragma once
// The estimated trajectory seen from above, coloured by each pose's translation error, over the ground
// truth, drawn by gnuplot (as evo's trajectory plot coloured by the APE).
#include <filesystem>
#include <string>

#include "hal/result.hpp"
#include "trajectory_metrics.hpp"

namespace ravon::eval {

// Pose i of `estimate` pairs with pose i of `truth`. Writes <stem>.csv and <stem>.gp beside `png`, then
// runs gnuplot (plots::render).
hal::Status write_trajectory_error(const std::filesystem::path& png, const Trajectory& estimate,
                                   const Trajectory& truth, const std::string& title);

}  // namespace ravon::eval
