#pragma once
// The live top view's map from metres on the ground plane to the panel's pixels: one scale on both axes,
// the horizontal axis to the right and the vertical one up the panel, fitted to a box of the world.
#include <Eigen/Core>
#include <algorithm>
#include <opencv2/core/types.hpp>

namespace ravon::apps {

class TopViewProjection {
 public:
  // Fits [lo, hi] (metres), grown about its centre to at least min_span_m on each axis, into a square panel
  // of size_px with margin_px free on every side.
  TopViewProjection(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int size_px, int margin_px,
                    double min_span_m)
      : centre_(0.5 * (lo + hi)),
        half_size_px_(0.5 * size_px),
        pixels_per_metre_((size_px - 2 * margin_px) /
                          std::max({hi.x() - lo.x(), hi.y() - lo.y(), min_span_m})) {}

  cv::Point pixel(const Eigen::Vector2d& metres) const {
    const Eigen::Vector2d offset = (metres - centre_) * pixels_per_metre_;
    return {cvRound(half_size_px_ + offset.x()), cvRound(half_size_px_ - offset.y())};
  }
  double pixels_per_metre() const { return pixels_per_metre_; }

 private:
  Eigen::Vector2d centre_;
  double half_size_px_;
  double pixels_per_metre_;
};

}  // namespace ravon::apps
