#pragma once
#include <array>

#include "hal/geometry.hpp"

namespace ravon::hal {

enum class DistortionModel { kNone, kRadialTangential };

struct CameraIntrinsics {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  DistortionModel model = DistortionModel::kNone;
  std::array<double, 5> distortion{};  // k1, k2, p1, p2, k3 (OpenCV order)
};

// Two cameras, either already rectified (KITTI's P0/P1) or raw with distortion and extrinsics (EuRoC).
struct StereoCalibration {
  CameraIntrinsics left;
  CameraIntrinsics right;
  RigidTransform right_from_left;  // maps points in the left camera frame into the right camera frame
  RigidTransform body_from_left;   // the left camera's pose on the platform (EuRoC's T_BS)
  bool rectified = false;          // true when the images are already rectified and undistorted
};

}  // namespace ravon::hal
