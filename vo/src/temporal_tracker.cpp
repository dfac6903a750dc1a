#include "vo/temporal_tracker.hpp"

namespace ravon::vo {

void TemporalTracker::track(const ImagePyramid& previous, const ImagePyramid& current,
                            std::span<const cv::Point2f> from, std::span<const cv::Point2f> initial,
                            std::vector<cv::Point2f>& to, std::vector<std::uint8_t>& ok, int levels) {
  const bool seeded = initial.size() == from.size();
  to.assign(seeded ? initial.begin() : from.begin(), seeded ? initial.end() : from.end());
  lk_.run(previous, current, from, to, ok, levels < 0 ? params_.levels : levels);
  back_.assign(from.begin(), from.end());
  lk_.run(current, previous, to, back_, back_ok_, params_.check_levels);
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
