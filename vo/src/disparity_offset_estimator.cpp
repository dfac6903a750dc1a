#include "vo/disparity_offset_estimator.hpp"

#include <algorithm>
#include <cmath>

namespace ravon::vo {

DisparityOffsetEstimator::DisparityOffsetEstimator(int window_frames, double prior_sigma_px, double limit_px)
    : window_(static_cast<std::size_t>(std::max(1, window_frames))),
      prior_information_(1.0 / (prior_sigma_px * prior_sigma_px)),
      limit_px_(limit_px) {}

void DisparityOffsetEstimator::add(double offset_px, double information) {
  if (!std::isfinite(offset_px) || !std::isfinite(information) || information <= 0) return;
  window_[next_] = {offset_px, information};
  next_ = (next_ + 1) % window_.size();
  count_ = std::min(count_ + 1, window_.size());
  double weighted = 0, total = prior_information_;
  for (std::size_t i = 0; i < count_; ++i) {
    weighted += window_[i].offset * window_[i].information;
    total += window_[i].information;
  }
  value_ = std::clamp(weighted / total, -limit_px_, limit_px_);
}

void DisparityOffsetEstimator::reset() {
  next_ = 0;
  count_ = 0;
  value_ = 0;
}

}  // namespace ravon::vo
