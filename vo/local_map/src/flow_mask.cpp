#include "local_map/flow_mask.hpp"

#include <opencv2/imgproc.hpp>

namespace ravon::local_map {

void wrong_flow_mask(cv::Size size, std::span<const cv::Point2f> wrong_flow, const FlowMaskParams& params,
                     cv::Mat& mask) {
  if (!params.enabled) {
    mask.release();
    return;
  }
  mask.create(size, CV_8UC1);
  mask.setTo(0);
  for (const cv::Point2f& p : wrong_flow)
    cv::circle(mask, cv::Point(cvRound(p.x), cvRound(p.y)), params.margin_px, cv::Scalar(255), cv::FILLED);
}

}  // namespace ravon::local_map
