#pragma once
// One image's LK pyramid (with derivatives), built once per frame and shared by temporal tracking and
// stereo matching. Rebuilding into the same object reuses its buffers.
#include <opencv2/core.hpp>
#include <vector>

#include "vo/params.hpp"

namespace ravon::vo {

class ImagePyramid {
 public:
  void build(const cv::Mat& image, const TrackerParams& params);
  const std::vector<cv::Mat>& levels() const { return levels_; }
  int max_level() const { return max_level_; }
  bool empty() const { return levels_.empty(); }
  void swap(ImagePyramid& other) noexcept {
    levels_.swap(other.levels_);
    std::swap(max_level_, other.max_level_);
  }

 private:
  std::vector<cv::Mat> levels_;
  int max_level_ = 0;
};

}  // namespace ravon::vo
