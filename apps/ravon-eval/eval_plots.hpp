#pragma once
// What `ravon-eval --plot DIR` draws, each as PNG with its CSV and gnuplot script: top_view, trajectory_error
// (coloured by the translation error), errors (translation and rotation error over time) and rpe_segments
// (the relative pose error per segment length).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hal/result.hpp"
#include "trajectory_metrics.hpp"

namespace ravon::eval {

// Pose i of `estimate` pairs with pose i of `truth`, at t_ns[i] (empty for KITTI files). Creates `dir`.
hal::Status write_eval_plots(const std::filesystem::path& dir, const Trajectory& estimate,
                             const Trajectory& truth, const std::vector<std::int64_t>& t_ns,
                             const TrajectoryMetrics& metrics, const std::string& title);

}  // namespace ravon::eval
