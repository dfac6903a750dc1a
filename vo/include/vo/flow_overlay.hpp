#pragma once
// The flow overlay of the paper's figure 5: on the left image, each track with a stereo match is drawn from
// its reference position to its current one, blue where the flow was kept and yellow where the filter
// classified it as wrong optical flow. Tracks without a verdict (no filter, or the odometry distrusted)
// are drawn as kept when RANSAC used them. vo only draws; writing the image is the caller's job.
#include <opencv2/core.hpp>

#include "vo/frame_report.hpp"

namespace ravon::vo {

struct OverlayStyle {
  cv::Scalar kept{255, 64, 0};       // BGR blue
  cv::Scalar rejected{0, 230, 255};  // BGR yellow
  int thickness = 1;
  int dot_radius = 2;
};

// `left` is Mono8 or BGR; `out` becomes a BGR copy with the flow drawn on it.
void draw_flow_overlay(const cv::Mat& left, const FrameReport& report, cv::Mat& out,
                       const OverlayStyle& style = {});

}  // namespace ravon::vo
