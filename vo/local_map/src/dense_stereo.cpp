#include "local_map/dense_stereo.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace ravon::local_map {

DenseStereo::DenseStereo(const DenseStereoParams& params, const RectifiedStereo& camera)
    : params_(params), camera_(camera) {
  const int area = params.block_size * params.block_size;
  matcher_ = cv::StereoSGBM::create(0, params.disparities, params.block_size, 8 * area, 32 * area, 1, 0,
                                    params.uniqueness, params.speckle_window, params.speckle_range,
                                    cv::StereoSGBM::MODE_SGBM_3WAY);
}

void DenseStereo::compute(const cv::Mat& left, const cv::Mat& right, const cv::Mat& exclude,
                          std::vector<Eigen::Vector3f>& points) {
  points.clear();
  const double s = std::min(1.0, static_cast<double>(params_.max_width_px) / left.cols);
  cv::resize(left, small_left_, cv::Size(), s, s, cv::INTER_AREA);
  cv::resize(right, small_right_, cv::Size(), s, s, cv::INTER_AREA);
  // SGBM leaves the first `disparities` columns unmatched; padded on the left, the pair has them matched
  // wherever their match lies inside the right image.
  const int pad = params_.disparities;
  cv::copyMakeBorder(small_left_, padded_left_, 0, 0, pad, 0, cv::BORDER_REPLICATE);
  cv::copyMakeBorder(small_right_, padded_right_, 0, 0, pad, 0, cv::BORDER_REPLICATE);
  matcher_->compute(padded_left_, padded_right_, padded_disparity_);
  disparity_ = padded_disparity_.colRange(pad, padded_disparity_.cols);
  const bool masked = !exclude.empty();
  // Nearest keeps a pixel excluded wherever the full image has it so at the sample point.
  if (masked) cv::resize(exclude, small_exclude_, small_left_.size(), 0, 0, cv::INTER_NEAREST);

  // Pixel centres map as u_small = (u + 0.5) s - 0.5.
  const double fx = camera_.fx * s, fy = camera_.fy * s;
  const double cx = (camera_.cx + 0.5) * s - 0.5, cy = (camera_.cy + 0.5) * s - 0.5;
  const double fb = fx * camera_.baseline_m;
  const double shift = camera_.disparity_shift * s;
  for (int v = 0; v < disparity_.rows; v += params_.stride) {
    const auto* row = disparity_.ptr<std::int16_t>(v);
    const std::uint8_t* skip = masked ? small_exclude_.ptr<std::uint8_t>(v) : nullptr;
    for (int u = 0; u < disparity_.cols; u += params_.stride) {
      if (row[u] <= 0 || (skip && skip[u])) continue;
      const double d = row[u] / 16.0 + shift;
      if (u - d < -0.5) continue;  // its match would lie in the padding
      if (d <= 0) continue;
      const double z = fb / d;
      points.emplace_back(static_cast<float>((u - cx) * z / fx), static_cast<float>((v - cy) * z / fy),
                          static_cast<float>(z));
    }
  }
}

}  // namespace ravon::local_map
