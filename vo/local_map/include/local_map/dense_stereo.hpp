#pragma once
// Dense stereo for the map (DESIGN.md step 9): OpenCV's StereoSGBM on the rectified pair at a reduced
// resolution, and the 3D points of its disparities in the left camera frame (x right, y down, z forward).
#include <Eigen/Core>
#include <opencv2/calib3d.hpp>
#include <vector>

#include "local_map/params.hpp"

namespace ravon::local_map {

// The rectified pair's pinhole, at full resolution.
struct RectifiedStereo {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double baseline_m = 0;
  double disparity_shift = 0;  // cx_right - cx_left, for pre-rectified input whose principal points differ
};

class DenseStereo {
 public:
  DenseStereo(const DenseStereoParams& params, const RectifiedStereo& camera);

  // Mono8 rectified images of equal size. `exclude` (CV_8U, full size, or empty) is non-zero where no point
  // may come from. `points` is refilled.
  void compute(const cv::Mat& left, const cv::Mat& right, const cv::Mat& exclude,
               std::vector<Eigen::Vector3f>& points);

  const cv::Mat& disparity() const { return disparity_; }  // CV_16S, 1/16 px, of the reduced images

 private:
  DenseStereoParams params_;
  RectifiedStereo camera_;
  cv::Ptr<cv::StereoSGBM> matcher_;
  cv::Mat small_left_, small_right_, small_exclude_, padded_left_, padded_right_, padded_disparity_,
      disparity_;
};

}  // namespace ravon::local_map
