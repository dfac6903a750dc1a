#pragma once
// Ground-truth trajectory files: EuRoC's state_groundtruth_estimate0/data.csv and TUM text files.
// Both give world_from_body poses with a unit quaternion.
#include <filesystem>
#include <string_view>
#include <vector>

#include "hal/geometry.hpp"
#include "hal/result.hpp"

namespace ravon::mocks::dataset {

// "#timestamp [ns], p_x, p_y, p_z, q_w, q_x, q_y, q_z[, v(3), b_w(3), b_a(3)]": 8 or 17 columns,
// time stamps strictly increasing, quaternions within 1% of unit length (they are normalised).
hal::Result<std::vector<hal::StampedPose>> parse_euroc_groundtruth_csv(std::string_view text,
                                                                       std::string_view file_name);

// "t[s] x y z qx qy qz qw" per line, '#' comments; times strictly increasing.
hal::Result<std::vector<hal::StampedPose>> parse_tum_trajectory(std::string_view text,
                                                                std::string_view file_name);

// The ground truth in an ASL folder's state_groundtruth_estimate0/: data.csv when present (full ns
// precision), else groundtruth_tum.txt; an empty list when neither exists.
hal::Result<std::vector<hal::StampedPose>> load_asl_ground_truth(
    const std::filesystem::path& groundtruth_folder);

}  // namespace ravon::mocks::dataset
