#include "vo/image_pyramid.hpp"

#include <opencv2/video/tracking.hpp>

namespace ravon::vo {

void ImagePyramid::build(const cv::Mat& image, const TrackerParams& params) {
  const cv::Size window(params.window_px, params.window_px);
  // The base level is copied (no input reuse): a keyframe's pyramid outlives the caller's image buffer.
  max_level_ = cv::buildOpticalFlowPyramid(image, levels_, window, params.levels, true,
                                           cv::BORDER_REFLECT_101, cv::BORDER_CONSTANT, false);
}

}  // namespace ravon::vo
