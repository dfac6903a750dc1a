#pragma once
// The stereo disparity offset, estimated online from the images alone: each frame's refinement gives an
// estimate and its marginal information; this keeps their information-weighted mean over a window of
// frames, with a weak prior at zero so that frames that say little (standing still) leave it alone.
#include <cstddef>
#include <vector>

namespace ravon::vo {

class DisparityOffsetEstimator {
 public:
  DisparityOffsetEstimator(int window_frames, double prior_sigma_px, double limit_px = 2.0);

  void add(double offset_px, double information);
  double value() const { return value_; }
  void reset();

 private:
  struct Sample {
    double offset;
    double information;
  };
  std::vector<Sample> window_;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  double prior_information_;
  double limit_px_;
  double value_ = 0;
};

}  // namespace ravon::vo
