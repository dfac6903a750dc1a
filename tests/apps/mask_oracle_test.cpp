// The sweeps' oracle control: which tracks it drops.
#include "mask_oracle.hpp"

#include <gtest/gtest.h>

#include <array>

namespace ravon::eval {
namespace {

vo::Correspondence track(double u0, double v0, double u1, double v1) {
  vo::Correspondence c;
  c.previous.u_left = u0;
  c.previous.v = v0;
  c.current.u_left = u1;
  c.current.v = v1;
  return c;
}

TEST(MaskOracle, DropsTheTracksThatStartOrEndOnADisturberAndKeepsTheRest) {
  cv::Mat keyframe(40, 60, CV_8U, cv::Scalar(0)), current(40, 60, CV_8U, cv::Scalar(0));
  keyframe(cv::Rect(10, 10, 10, 10)).setTo(1);  // a disturber at the keyframe
  current(cv::Rect(40, 20, 10, 10)).setTo(2);   // another one now
  const std::array tracks{
      track(12, 12, 30, 30),   // starts on the first disturber
      track(30, 5, 44, 24),    // ends on the second
      track(30, 5, 31, 6),     // neither
      track(19.4, 12, 25, 5),  // rounds onto the first disturber's last column
      track(19.6, 12, 25, 5),  // rounds off it
      track(-3, 12, 70, 90),   // outside both images
  };
  const std::array expected{vo::TrackClass::kWrongFlow,  vo::TrackClass::kWrongFlow,
                            vo::TrackClass::kConsistent, vo::TrackClass::kWrongFlow,
                            vo::TrackClass::kConsistent, vo::TrackClass::kConsistent};
  MaskOracle oracle;
  oracle.set_masks(keyframe, current);
  std::array<vo::TrackClass, tracks.size()> verdicts{};
  oracle.classify(tracks, vo::MotionPrior{}, vo::StereoGeometry{}, verdicts);
  EXPECT_EQ(verdicts, expected);
  EXPECT_TRUE(oracle.prior_trusted());
  EXPECT_FALSE(oracle.overrule(nullptr));

  oracle.set_masks(cv::Mat(), cv::Mat());  // no disturbers known: nothing is dropped
  oracle.classify(tracks, vo::MotionPrior{}, vo::StereoGeometry{}, verdicts);
  for (const vo::TrackClass verdict : verdicts) EXPECT_EQ(verdict, vo::TrackClass::kConsistent);
}

}  // namespace
}  // namespace ravon::eval
