#pragma once
// A top view of an estimated trajectory against a reference (the ground truth, or on a live run the wheel
// odometry), drawn with OpenCV.
#include <filesystem>
#include <string>

#include "hal/result.hpp"
#include "trajectory_metrics.hpp"

namespace ravon::eval {

// Projects onto x-z when the reference moves mostly along z (a camera frame, z forward), else onto x-y (a
// vehicle or world frame, z up); both trajectories anchored at the identity. An empty reference draws the
// estimate alone. Writes a PNG.
hal::Status write_top_view(const std::filesystem::path& file, const Trajectory& estimate,
                           const Trajectory& reference, const std::string& title,
                           const std::string& reference_label = "ground truth");

}  // namespace ravon::eval
