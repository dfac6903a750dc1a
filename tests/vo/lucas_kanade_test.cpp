#include "vo/lucas_kanade.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "synthetic.hpp"
#include "vo/feature_detector.hpp"

namespace ravon::vo {
namespace {

struct Result {
  std::vector<cv::Point2f> to;
  std::vector<std::uint8_t> ok;
};

// A reused tracker must search as a fresh one does: OpenCV's calc() rewrites its stored settings.
TEST(LucasKanade, EveryCallOnOneTrackerGivesWhatOpenCvsFreeFunctionGives) {
  const cv::Mat image = test::random_texture({320, 240}, 11);
  const cv::Mat moved = test::shifted(image, 2.61, -1.37);
  TrackerParams params;
  ImagePyramid a, b;
  a.build(image, params);
  b.build(moved, params);
  std::vector<cv::Point2f> from;
  FeatureDetector(DetectorParams{}, image.size()).refill(a, from);
  ASSERT_GT(from.size(), 100u);

  Result reference{from, {}};
  cv::calcOpticalFlowPyrLK(a.levels(), b.levels(), from, reference.to, reference.ok, cv::noArray(),
                           cv::Size(params.window_px, params.window_px), params.levels,
                           cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                            params.max_iterations, params.epsilon),
                           cv::OPTFLOW_USE_INITIAL_FLOW, params.min_eigen_threshold);

  LucasKanade lk(params);
  for (int call = 0; call < 4; ++call) {
    // A shallower search in between must not limit the later full ones.
    Result shallow{from, {}};
    lk.run(a, b, from, shallow.to, shallow.ok, 0);
    Result full{from, {}};
    lk.run(a, b, from, full.to, full.ok, params.levels);
    EXPECT_EQ(full.ok, reference.ok) << "call " << call;
    EXPECT_EQ(0, std::memcmp(full.to.data(), reference.to.data(), full.to.size() * sizeof(cv::Point2f)))
        << "call " << call;
  }
}

}  // namespace
}  // namespace ravon::vo
