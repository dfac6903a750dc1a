#pragma once
// The official KITTI odometry layout:
//   <root>/sequences/NN/{image_0,image_1}/*.png, calib.txt (P0:, P1: ...), times.txt
//   <root>/poses/NN.txt (optional ground truth, one 3x4 row-major camera-to-world matrix per line)
#include <array>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include "hal/calibration.hpp"
#include "hal/geometry.hpp"
#include "hal/result.hpp"
#include "mocks/dataset/stereo_dataset.hpp"

namespace ravon::mocks::dataset {

// The rectified 3x4 projection matrices P0 (left) and P1 (right), row-major.
struct KittiProjections {
  std::array<double, 12> left{};
  std::array<double, 12> right{};
};

// calib.txt: lines "NAME: v v v ..."; P0..P3 and Tr must have 12 finite numbers; P0 and P1 are required.
hal::Result<KittiProjections> parse_kitti_calib(std::string_view text, std::string_view file_name);

// A rectified pair from P0/P1: shared intrinsics, right_from_left = (-baseline, 0, 0), no distortion.
// baseline = -P1[0][3] / P1[0][0] (for P0 with a zero fourth column). Images are width x height.
hal::Result<hal::StereoCalibration> kitti_stereo_calibration(const KittiProjections& projections, int width,
                                                             int height, std::string_view file_name);

// times.txt: one time in seconds per line, non-decreasing; returned in ns.
hal::Result<std::vector<std::int64_t>> parse_kitti_times(std::string_view text, std::string_view file_name);

// poses/NN.txt: one 3x4 row-major matrix (12 numbers) per line with an orthonormal rotation.
hal::Result<std::vector<hal::RigidTransform>> parse_kitti_poses(std::string_view text,
                                                                std::string_view file_name);

// A sequence folder (<root>/sequences/NN). Left and right images pair by file name; their count must
// equal the lines of times.txt, and of poses/NN.txt when that file exists. Ground truth is the left
// camera's pose (GroundTruthFrame::kLeftCamera) stamped with times.txt. Stamps: device time and host
// arrival = times.txt in ns; frame ids and sequence = the pair index; body_from_left = identity.
hal::Result<StereoDataset> load_kitti_sequence(const std::filesystem::path& sequence_folder);

}  // namespace ravon::mocks::dataset
