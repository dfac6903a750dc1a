#pragma once
// A top view of an estimated trajectory against the ground truth, drawn with OpenCV.
#include <filesystem>
#include <string>

#include "hal/result.hpp"
#include "trajectory_metrics.hpp"

namespace ravon::eval {

// Projects onto x-z when the truth moves mostly along z (a camera frame, z forward), else onto x-y (a
// vehicle or world frame, z up); both trajectories anchored at the identity. Writes a PNG.
hal::Status write_top_view(const std::filesystem::path& file, const Trajectory& estimate,
                           const Trajectory& truth, const std::string& title);

}  // namespace ravon::eval
