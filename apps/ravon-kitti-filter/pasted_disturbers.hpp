#pragma once
// Synthetic moving disturbers pasted into real stereo frames: textured rectangles that move on their own,
// independently of the camera, each a fronto-parallel object at its own depth. A patch sits at (x, y) in
// the left image and at (x - disparity, y) in the right one, with the same texture, so stereo matching
// sees an object at depth fx * baseline / disparity. Each frame the patch moves by its own image velocity
// (bouncing off the image borders) and its disparity drifts slowly, as an object that also moves in depth.
//
// The patches cover a chosen share of the left image: their size is set (by bisection over the whole
// sequence's motion, before any frame is seen) so that the mean share of the union of the patches meets
// it. Everything follows from the seed; the frames' content plays no part. The id mask says which left
// pixels are pasted, so wrong-flow verdicts can be scored.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "hal/result.hpp"

namespace ravon::kitti_filter {

struct PasteOptions {
  double coverage = 0.25;  // target mean share of the left image covered by patches, 0..0.9
  std::uint64_t seed = 1;
  int patches = 6;
  double min_depth_m = 5, max_depth_m = 20;
  double min_speed_px = 3, max_speed_px = 10;  // the patch's own image motion per frame
  double max_disparity_rate_px = 0.4;          // per frame
  int texture_cell_px = 6;                     // grain of the random texture
  int texture_low = 20, texture_high = 235;    // its grey levels, uniform in [low, high]
};

struct PatchState {
  int x = 0, y = 0;   // top-left corner in the left image, whole pixels
  int disparity = 0;  // whole pixels: the right image holds the patch at x - disparity
};

class PastedDisturbers {
 public:
  // fx and baseline turn the depth range into disparities; `frames` is the sequence length.
  static hal::Result<PastedDisturbers> create(const PasteOptions& options, int width, int height, double fx,
                                              double baseline_m, std::size_t frames);

  // Pastes frame `frame`'s patches into the Mono8 images in place and writes the left image's id mask
  // (CV_8U: 0 = real pixel, k = patch k-1; later patches cover earlier ones).
  void paste(std::size_t frame, cv::Mat& left, cv::Mat& right, cv::Mat& ids) const;
  // The id mask alone.
  void id_mask(std::size_t frame, cv::Mat& ids) const;
  // The mean share of the left image the patches cover over the sequence.
  double mean_coverage() const { return mean_coverage_; }
  int patch_count() const { return static_cast<int>(sizes_.size()); }
  const PatchState& state(std::size_t frame, int patch) const {
    return states_[frame * sizes_.size() + static_cast<std::size_t>(patch)];
  }
  cv::Size size(int patch) const { return sizes_[static_cast<std::size_t>(patch)]; }

 private:
  PastedDisturbers() = default;

  int width_ = 0, height_ = 0;
  std::size_t frames_ = 0;
  std::vector<cv::Size> sizes_;
  std::vector<cv::Mat> textures_;
  std::vector<PatchState> states_;  // frame-major
  double mean_coverage_ = 0;
};

}  // namespace ravon::kitti_filter
