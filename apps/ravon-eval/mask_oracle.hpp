#pragma once
// A control for the disturber sweeps, not a filter a robot could run: it drops every track that lies on a
// disturber in the mask of the keyframe or of the current frame, and keeps all others. It is what a perfect
// wrong-flow classifier could at best give the pose estimate: the part of the world the disturbers leave
// visible. It never overrules a pose and never distrusts the odometry.
#include <opencv2/core.hpp>

#include "vo/track_filter.hpp"

namespace ravon::eval {

class MaskOracle : public vo::TrackFilter {
 public:
  // The masks (CV_8U, 0 = not a disturber) that the next classify() looks the tracks up in: the keyframe's
  // at a track's start, the current frame's at its end. An empty mask marks nothing.
  void set_masks(const cv::Mat& keyframe, const cv::Mat& current) {
    keyframe_ = keyframe;
    current_ = current;
  }

  void classify(std::span<const vo::Correspondence> correspondences, const vo::MotionPrior& prior,
                const vo::StereoGeometry& geometry, std::span<vo::TrackClass> verdicts) override;

 private:
  cv::Mat keyframe_, current_;
};

}  // namespace ravon::eval
