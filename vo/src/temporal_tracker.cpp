#include "vo/temporal_tracker.hpp"

#include <algorithm>
#include <opencv2/video/tracking.hpp>

namespace ravon::vo {

void run_lk(const ImagePyramid& from_pyramid, const ImagePyramid& to_pyramid,
            std::span<const cv::Point2f> from, std::vector<cv::Point2f>& to, std::vector<std::uint8_t>& ok,
            std::vector<float>& error, const TrackerParams& params, int max_level) {
  ok.resize(from.size());
  error.resize(from.size());
  if (from.empty()) return;
  const cv::Mat from_mat(static_cast<int>(from.size()), 1, CV_32FC2, const_cast<cv::Point2f*>(from.data()));
  cv::Mat to_mat(static_cast<int>(to.size()), 1, CV_32FC2, to.data());
  cv::Mat ok_mat(static_cast<int>(ok.size()), 1, CV_8U, ok.data());
  cv::Mat error_mat(static_cast<int>(error.size()), 1, CV_32F, error.data());
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, params.max_iterations,
                                  params.epsilon);
  cv::calcOpticalFlowPyrLK(from_pyramid.levels(), to_pyramid.levels(), from_mat, to_mat, ok_mat, error_mat,
                           cv::Size(params.window_px, params.window_px),
                           std::min({max_level, from_pyramid.max_level(), to_pyramid.max_level()}), criteria,
                           cv::OPTFLOW_USE_INITIAL_FLOW, params.min_eigen_threshold);
}

void TemporalTracker::track(const ImagePyramid& previous, const ImagePyramid& current,
                            std::span<const cv::Point2f> from, std::span<const cv::Point2f> initial,
                            std::vector<cv::Point2f>& to, std::vector<std::uint8_t>& ok, int levels) {
  const bool seeded = initial.size() == from.size();
  to.assign(seeded ? initial.begin() : from.begin(), seeded ? initial.end() : from.end());
  run_lk(previous, current, from, to, ok, error_, params_, levels < 0 ? params_.levels : levels);
  back_.assign(from.begin(), from.end());
  run_lk(current, previous, to, back_, back_ok_, error_, params_, params_.check_levels);
  const float limit2 = static_cast<float>(params_.forward_backward_px * params_.forward_backward_px);
  const float width = static_cast<float>(current.levels()[0].cols);
  const float height = static_cast<float>(current.levels()[0].rows);
  for (std::size_t i = 0; i < from.size(); ++i) {
    const cv::Point2f d = back_[i] - from[i];
    const cv::Point2f p = to[i];
    const bool inside = p.x >= 0 && p.y >= 0 && p.x <= width - 1 && p.y <= height - 1;
    ok[i] = static_cast<std::uint8_t>(ok[i] && back_ok_[i] && inside && d.dot(d) <= limit2);
  }
}

}  // namespace ravon::vo
