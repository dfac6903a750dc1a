#include "vo/temporal_tracker.hpp"

#include <gtest/gtest.h>

#include "synthetic.hpp"
#include "vo/feature_detector.hpp"

namespace ravon::vo {
namespace {

struct Tracked {
  std::vector<cv::Point2f> from, to;
  std::vector<std::uint8_t> ok;
};

Tracked track_shift(double dx, double dy, bool seeded) {
  const cv::Mat image = test::random_texture({320, 240}, 7);
  const cv::Mat moved = test::shifted(image, dx, dy);
  TrackerParams params;
  ImagePyramid a, b;
  a.build(image, params);
  b.build(moved, params);
  Tracked t;
  FeatureDetector detector(DetectorParams{}, image.size());
  detector.refill(a, t.from);
  std::vector<cv::Point2f> seeds;
  if (seeded) {
    for (const auto& p : t.from)
      seeds.push_back(p + cv::Point2f(static_cast<float>(dx), static_cast<float>(dy)));
  }
  TemporalTracker tracker(params);
  tracker.track(a, b, t.from, seeds, t.to, t.ok);
  return t;
}

TEST(TemporalTracker, FollowsAKnownSubpixelShift) {
  const double dx = 3.37, dy = -1.72;
  const Tracked t = track_shift(dx, dy, false);
  ASSERT_GT(t.from.size(), 100u);
  int good = 0;
  double worst = 0, sum = 0;
  for (std::size_t i = 0; i < t.from.size(); ++i) {
    const cv::Point2f p = t.from[i] + cv::Point2f(static_cast<float>(dx), static_cast<float>(dy));
    // Points whose shifted window reaches the reflected border are allowed to fail.
    if (p.x < 15 || p.y < 15 || p.x > 305 || p.y > 225 || !t.ok[i]) continue;
    ++good;
    const double error = cv::norm(t.to[i] - p);
    worst = std::max(worst, error);
    sum += error;
  }
  EXPECT_GT(good, static_cast<int>(0.8 * static_cast<double>(t.from.size())));
  EXPECT_LT(sum / good, 0.03);
  EXPECT_LT(worst, 0.2);
}

TEST(TemporalTracker, ASeedLetsItFollowAShiftBeyondThePyramidsReach) {
  const double dx = 150, dy = 4;  // too far for 4 levels of an 11 px window without help
  const Tracked unseeded = track_shift(dx, dy, false);
  const Tracked seeded = track_shift(dx, dy, true);
  auto correct = [&](const Tracked& t) {
    int n = 0;
    for (std::size_t i = 0; i < t.from.size(); ++i) {
      const cv::Point2f p = t.from[i] + cv::Point2f(static_cast<float>(dx), static_cast<float>(dy));
      n += t.ok[i] && cv::norm(t.to[i] - p) < 0.2 ? 1 : 0;
    }
    return n;
  };
  EXPECT_GT(correct(seeded), 50);
  EXPECT_GT(correct(seeded), 3 * correct(unseeded));
}

TEST(TemporalTracker, TheForwardBackwardCheckRejectsAnUnrelatedImage) {
  TrackerParams params;
  ImagePyramid a, b;
  a.build(test::random_texture({320, 240}, 1), params);
  b.build(test::random_texture({320, 240}, 2), params);
  std::vector<cv::Point2f> from, to;
  std::vector<std::uint8_t> ok;
  FeatureDetector detector(DetectorParams{}, {320, 240});
  detector.refill(a, from);
  TemporalTracker(params).track(a, b, from, {}, to, ok);
  int kept = 0;
  for (auto k : ok) kept += k;
  EXPECT_LT(kept, static_cast<int>(from.size() / 10));
}

}  // namespace
}  // namespace ravon::vo
