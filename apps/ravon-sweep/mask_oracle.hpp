#pragma once
// A control for the sweep, not a filter a robot could run: it drops every track that starts on a disturber
// in the simulator's object mask of the keyframe, and keeps all others. It is what a perfect wrong-flow
// classifier could at best give the pose estimate: the static world the disturbers leave visible. It never
// overrules a pose and never distrusts the odometry.
#include <opencv2/core.hpp>

#include "vo/track_filter.hpp"

namespace ravon::sweep {

class MaskOracle : public vo::TrackFilter {
 public:
  // The keyframe's object mask (CV_8U, 0 = static world) that the next classify() looks tracks up in;
  // an empty mask keeps every track.
  void set_keyframe_mask(const cv::Mat& object_id) { mask_ = object_id; }

  void classify(std::span<const vo::Correspondence> correspondences, const vo::MotionPrior& prior,
                const vo::StereoGeometry& geometry, std::span<vo::TrackClass> verdicts) override;

 private:
  cv::Mat mask_;
};

}  // namespace ravon::sweep
