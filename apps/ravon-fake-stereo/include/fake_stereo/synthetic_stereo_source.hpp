#pragma once
// Deterministic synthetic stereo pairs, for a bench or a test with no dataset at hand: a textured left
// image that changes every frame and a right image that is the left one shifted by a fixed disparity.
// The same arguments give the same bytes, so a test can regenerate what the fake cameras served.
#include <cstdint>

#include "hal/stereo_camera.hpp"

namespace ravon::fake_stereo {

struct SyntheticOptions {
  int width = 1241;
  int height = 376;
  std::size_t frames = 30;
  double rate_hz = 30.0;
  std::int64_t first_stamp_ns = 1'000'000'000;
};

// Pixel (x, y) of frame `index`, left (right = false) or right image.
std::uint8_t synthetic_pixel(int x, int y, std::size_t index, bool right);

class SyntheticStereoSource final : public hal::StereoCamera {
 public:
  explicit SyntheticStereoSource(SyntheticOptions options) : options_(options) {}

  hal::Status start() override;
  void stop() override { running_ = false; }
  hal::Result<hal::StereoFrame> receive(std::chrono::milliseconds timeout) override;
  hal::CameraStatistics statistics() const override { return statistics_; }

 private:
  SyntheticOptions options_;
  bool running_ = false;
  std::size_t next_ = 0;
  hal::CameraStatistics statistics_;
};

}  // namespace ravon::fake_stereo
