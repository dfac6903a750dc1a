#include "vo/stereo_matcher.hpp"

#include <cmath>

namespace ravon::vo {

StereoMatcher::StereoMatcher(const StereoParams& params, const TrackerParams& tracker,
                             const StereoGeometry& geometry)
    : params_(params), tracker_(tracker), geometry_(geometry), lk_(tracker) {}

double StereoMatcher::depth_sigma(double depth) const {
  return depth * depth / geometry_.focal_baseline() * params_.disparity_sigma_px;
}

void StereoMatcher::match(const ImagePyramid& left, const ImagePyramid& right,
                          std::span<const cv::Point2f> left_points, std::span<const float> disparity_guess,
                          double disparity_offset, std::vector<StereoObservation>& observations,
                          std::vector<std::uint8_t>& ok) {
  const std::size_t n = left_points.size();
  const bool guessed = disparity_guess.size() == n;
  right_.resize(n);
  bool all_guessed = guessed;
  for (std::size_t i = 0; i < n; ++i) {
    const float guess = guessed && disparity_guess[i] > 0 ? disparity_guess[i] : 0.0f;
    all_guessed = all_guessed && guess > 0;
    right_[i] = left_points[i] - cv::Point2f(guess, 0);
  }
  lk_.run(left, right, left_points, right_, ok, all_guessed ? tracker_.guided_levels : tracker_.levels);
  back_.assign(left_points.begin(), left_points.end());
  lk_.run(right, left, right_, back_, back_ok_, tracker_.check_levels);

  const double near = params_.min_depth_baselines * geometry_.baseline;
  const double far = params_.max_depth_baselines * geometry_.baseline;
  const double lr2 = params_.left_right_px * params_.left_right_px;
  observations.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const StereoObservation obs{static_cast<double>(left_points[i].x), static_cast<double>(left_points[i].y),
                                static_cast<double>(right_[i].x)};
    observations[i] = obs;
    const double dy = static_cast<double>(right_[i].y - left_points[i].y);
    const double disparity = obs.u_left - obs.u_right + geometry_.disparity_shift + disparity_offset;
    const cv::Point2f back = back_[i] - left_points[i];
    bool good = ok[i] && back_ok_[i] && std::abs(dy) <= params_.max_dy_px &&
                static_cast<double>(back.dot(back)) <= lr2 && disparity >= params_.min_disparity_px &&
                disparity <= params_.max_disparity_px && right_[i].x >= 0;
    if (good) {
      const double depth = geometry_.focal_baseline() / disparity;
      good = depth >= near && depth <= far;
    }
    ok[i] = static_cast<std::uint8_t>(good);
  }
}

}  // namespace ravon::vo
