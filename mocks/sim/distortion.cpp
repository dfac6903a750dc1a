#include "distortion.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace ravon::mocks::sim {

Distortion::Distortion(const RigConfig& rig) : canvas_width_(rig.width), canvas_height_(rig.height) {
  active_ = std::any_of(rig.distortion.begin(), rig.distortion.end(), [](double k) { return k != 0.0; });
  if (!active_) return;
  const cv::Matx33d camera(rig.fx, 0, rig.cx, 0, rig.fy, rig.cy, 0, 0, 1);
  const cv::Mat coefficients(5, 1, CV_64F, const_cast<double*>(rig.distortion.data()));
  std::vector<cv::Point2d> distorted;
  distorted.reserve(static_cast<std::size_t>(rig.width) * static_cast<std::size_t>(rig.height));
  for (int v = 0; v < rig.height; ++v)
    for (int u = 0; u < rig.width; ++u) distorted.emplace_back(u, v);
  std::vector<cv::Point2d> pinhole;
  cv::undistortPoints(distorted, pinhole, camera, coefficients, cv::noArray(), camera,
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  double min_x = 0, min_y = 0, max_x = rig.width - 1.0, max_y = rig.height - 1.0;
  for (const cv::Point2d& p : pinhole) {
    min_x = std::min(min_x, p.x);
    min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
  crop_x_ = static_cast<int>(std::ceil(-min_x)) + 2;
  crop_y_ = static_cast<int>(std::ceil(-min_y)) + 2;
  canvas_width_ = crop_x_ + static_cast<int>(std::ceil(max_x)) + 3;
  canvas_height_ = crop_y_ + static_cast<int>(std::ceil(max_y)) + 3;
  map_x_.create(rig.height, rig.width, CV_32F);
  map_y_.create(rig.height, rig.width, CV_32F);
  for (int v = 0; v < rig.height; ++v) {
    for (int u = 0; u < rig.width; ++u) {
      const cv::Point2d& p = pinhole[static_cast<std::size_t>(v * rig.width + u)];
      map_x_.at<float>(v, u) = static_cast<float>(p.x + crop_x_);
      map_y_.at<float>(v, u) = static_cast<float>(p.y + crop_y_);
    }
  }
}

void Distortion::apply(const cv::Mat& canvas, cv::Mat& out) const {
  cv::remap(canvas, out, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
}

}  // namespace ravon::mocks::sim
