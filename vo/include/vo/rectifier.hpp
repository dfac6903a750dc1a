#pragma once
// Turns a stereo calibration into rectified geometry and per-pixel maps, computed once. Images that are
// already rectified (KITTI) pass through as views, without a copy.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "hal/calibration.hpp"
#include "hal/result.hpp"
#include "vo/stereo_geometry.hpp"

namespace ravon::vo {

class Rectifier {
 public:
  // Fails with kConfig and a message naming the field when the calibration is unusable.
  static hal::Result<Rectifier> create(const hal::StereoCalibration& calibration);

  // Writes the rectified pair into the outputs, reusing their buffers. The inputs must have the
  // calibration's size (checked by the caller, see StereoOdometry).
  void rectify(const cv::Mat& left_raw, const cv::Mat& right_raw, cv::Mat& left, cv::Mat& right) const;

  const StereoGeometry& geometry() const { return geometry_; }
  // The rectified left camera's pose in the raw left camera frame (identity for rectified input).
  const Eigen::Isometry3d& left_raw_from_rectified() const { return left_raw_from_rectified_; }
  bool passes_through() const { return map_left_x_.empty(); }

 private:
  StereoGeometry geometry_;
  Eigen::Isometry3d left_raw_from_rectified_ = Eigen::Isometry3d::Identity();
  cv::Mat map_left_x_, map_left_y_, map_right_x_, map_right_y_;
};

}  // namespace ravon::vo
