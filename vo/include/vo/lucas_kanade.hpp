#pragma once
// OpenCV's pyramidal Lucas-Kanade on prebuilt pyramids. One tracker object serves every call: the free
// cv::calcOpticalFlowPyrLK creates (allocates) a new one each time, and also computes a per-point error
// that nothing here reads.
#include <cstdint>
#include <opencv2/video/tracking.hpp>
#include <span>
#include <vector>

#include "vo/image_pyramid.hpp"
#include "vo/params.hpp"

namespace ravon::vo {

class LucasKanade {
 public:
  explicit LucasKanade(const TrackerParams& params);
  // Owns a mutable OpenCV object: copies would share it.
  LucasKanade(const LucasKanade&) = delete;
  LucasKanade& operator=(const LucasKanade&) = delete;
  LucasKanade(LucasKanade&&) = default;
  LucasKanade& operator=(LucasKanade&&) = default;

  // Tracks `from` into `to`, which holds the starting positions on entry; writes 1/0 per point to `ok`.
  // Searches at most `max_level` levels above the base image.
  void run(const ImagePyramid& from_pyramid, const ImagePyramid& to_pyramid,
           std::span<const cv::Point2f> from, std::vector<cv::Point2f>& to, std::vector<std::uint8_t>& ok,
           int max_level);

 private:
  cv::TermCriteria criteria_;
  cv::Ptr<cv::SparsePyrLKOpticalFlow> lk_;
};

}  // namespace ravon::vo
