#pragma once
// OpenCV's stereo calibration file (cv::FileStorage YAML/XML/JSON, as cv::stereoCalibrate users write it).
//
// Required keys:
//   image_width, image_height  integers (both cameras share the size)
//   K1, K2                     3x3 camera matrices [fx 0 cx; 0 fy cy; 0 0 1] (!!opencv-matrix)
//   D1, D2                     1x4 / 1x5 (or Nx1) radial-tangential coefficients k1 k2 p1 p2 [k3];
//                              all-zero means no distortion
//   R, T                       3x3 rotation and 3x1 translation (metres) mapping left-camera points
//                              into the right camera: x_right = R x_left + T (stereoCalibrate's R, T)
// Optional key:
//   T_body_left                4x4 rigid transform, the left camera's pose on the platform (default I)
// The result has rectified = false.
#include <filesystem>
#include <string_view>

#include "hal/calibration.hpp"
#include "hal/result.hpp"

namespace ravon::mocks::dataset {

hal::Result<hal::StereoCalibration> parse_opencv_stereo_calibration(std::string_view text,
                                                                    std::string_view file_name);

hal::Result<hal::StereoCalibration> load_opencv_stereo_calibration(const std::filesystem::path& file);

}  // namespace ravon::mocks::dataset
