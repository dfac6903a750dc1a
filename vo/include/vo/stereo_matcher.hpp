#pragma once
// Lucas-Kanade from the rectified left image to the right one, gated by the epipolar line (|dy| small),
// a disparity range, the depth range in which disparity is trusted, and left-right consistency.
#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "vo/image_pyramid.hpp"
#include "vo/lucas_kanade.hpp"
#include "vo/params.hpp"
#include "vo/stereo_geometry.hpp"

namespace ravon::vo {

class StereoMatcher {
 public:
  StereoMatcher(const StereoParams& params, const TrackerParams& tracker, const StereoGeometry& geometry);

  // Finds each left point in the right image. `disparity_guess` is empty or holds one guess per point
  // (negative for none). Writes one observation and 1/0 per point.
  void match(const ImagePyramid& left, const ImagePyramid& right, std::span<const cv::Point2f> left_points,
             std::span<const float> disparity_guess, double disparity_offset,
             std::vector<StereoObservation>& observations, std::vector<std::uint8_t>& ok);

  // The depth standard deviation of a triangulated point, from the disparity noise.
  double depth_sigma(double depth) const;

 private:
  StereoParams params_;
  TrackerParams tracker_;
  StereoGeometry geometry_;
  LucasKanade lk_;
  std::vector<cv::Point2f> right_, back_;
  std::vector<std::uint8_t> back_ok_;
};

}  // namespace ravon::vo
