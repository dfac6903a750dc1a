#pragma once
// Where the odometry gate saw wrong optical flow (a moving disturber), the map takes no points: a disc of
// `margin_px` around every such track, in the left image. Only what the robot has: the gate's verdicts.
#include <opencv2/core.hpp>
#include <span>

#include "local_map/params.hpp"

namespace ravon::local_map {

// `mask` (CV_8U, `size`) is 255 inside the discs and 0 elsewhere; with masking disabled it is released.
void wrong_flow_mask(cv::Size size, std::span<const cv::Point2f> wrong_flow, const FlowMaskParams& params,
                     cv::Mat& mask);

}  // namespace ravon::local_map
