#pragma once
// Lens distortion by remapping: the scene is rendered as a pinhole image on a canvas large enough to hold
// every ray the distorted camera sees, then each distorted pixel samples the canvas where its ray lands.
#include <opencv2/core.hpp>

#include "mocks/sim/config.hpp"

namespace ravon::mocks::sim {

class Distortion {
 public:
  explicit Distortion(const RigConfig& rig);

  bool active() const { return active_; }
  // The pinhole canvas to render: its size, and where the output's pinhole image (fx, fy, cx, cy, width x
  // height) starts in it.
  int canvas_width() const { return canvas_width_; }
  int canvas_height() const { return canvas_height_; }
  int crop_x() const { return crop_x_; }
  int crop_y() const { return crop_y_; }
  // Distorts a canvas (CV_8U, canvas size) into `out` (output size).
  void apply(const cv::Mat& canvas, cv::Mat& out) const;

 private:
  bool active_ = false;
  int canvas_width_, canvas_height_;
  int crop_x_ = 0, crop_y_ = 0;
  cv::Mat map_x_, map_y_;
};

}  // namespace ravon::mocks::sim
