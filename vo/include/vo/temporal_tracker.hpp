#pragma once
// Pyramidal Lucas-Kanade from the previous left image to the current one, with a forward-backward
// consistency check. Optional per-feature initial positions let a motion predictor seed each search.
#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "vo/image_pyramid.hpp"
#include "vo/lucas_kanade.hpp"
#include "vo/params.hpp"

namespace ravon::vo {

class TemporalTracker {
 public:
  explicit TemporalTracker(const TrackerParams& params) : params_(params), lk_(params) {}

  // Tracks `from` (in `previous`) into `current`. `initial` is empty, or holds one starting position per
  // point. Writes the tracked positions to `to` and 1/0 per point to `ok`. `levels` < 0 searches the
  // full pyramid; a good seed needs fewer levels.
  void track(const ImagePyramid& previous, const ImagePyramid& current, std::span<const cv::Point2f> from,
             std::span<const cv::Point2f> initial, std::vector<cv::Point2f>& to,
             std::vector<std::uint8_t>& ok, int levels = -1);

 private:
  TrackerParams params_;
  LucasKanade lk_;
  std::vector<cv::Point2f> back_;
  std::vector<std::uint8_t> back_ok_;
};

}  // namespace ravon::vo
