#include "vo/lucas_kanade.hpp"

#include <algorithm>

namespace ravon::vo {

LucasKanade::LucasKanade(const TrackerParams& params)
    : criteria_(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, params.max_iterations, params.epsilon),
      lk_(cv::SparsePyrLKOpticalFlow::create(cv::Size(params.window_px, params.window_px), params.levels,
                                             criteria_, cv::OPTFLOW_USE_INITIAL_FLOW,
                                             params.min_eigen_threshold)) {}

void LucasKanade::run(const ImagePyramid& from_pyramid, const ImagePyramid& to_pyramid,
                      std::span<const cv::Point2f> from, std::vector<cv::Point2f>& to,
                      std::vector<std::uint8_t>& ok, int max_level) {
  ok.resize(from.size());
  if (from.empty()) return;
  const cv::Mat from_mat(static_cast<int>(from.size()), 1, CV_32FC2, const_cast<cv::Point2f*>(from.data()));
  cv::Mat to_mat(static_cast<int>(to.size()), 1, CV_32FC2, to.data());
  cv::Mat ok_mat(static_cast<int>(ok.size()), 1, CV_8U, ok.data());
  // calc() squares its stored epsilon and lowers its stored level count in place, every call: both are
  // set afresh each time.
  lk_->setTermCriteria(criteria_);
  lk_->setMaxLevel(std::min({max_level, from_pyramid.max_level(), to_pyramid.max_level()}));
  lk_->calc(from_pyramid.levels(), to_pyramid.levels(), from_mat, to_mat, ok_mat, cv::noArray());
}

}  // namespace ravon::vo
