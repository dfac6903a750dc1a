// The pasted disturbers: the mask covers the requested share, left and right hold the same texture one
// disparity apart, the patches move on their own, and the seed repeats them.
#include "pasted_disturbers.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ravon::kitti_filter {
namespace {

// The KITTI excerpt's geometry.
constexpr int kWidth = 1241, kHeight = 376;
constexpr double kFx = 707.09, kBaseline = 0.537;
constexpr std::size_t kFrames = 51;

hal::Result<PastedDisturbers> make(double coverage, std::uint64_t seed = 1, int patches = 6) {
  PasteOptions o;
  o.coverage = coverage;
  o.seed = seed;
  o.patches = patches;
  return PastedDisturbers::create(o, kWidth, kHeight, kFx, kBaseline, kFrames);
}

TEST(PastedDisturbers, MaskCoversTheRequestedShare) {
  for (const double coverage : {0.10, 0.25, 0.40}) {
    auto paste = make(coverage);
    ASSERT_TRUE(paste) << paste.error().message;
    double share_sum = 0;
    cv::Mat ids;
    for (std::size_t f = 0; f < kFrames; ++f) {
      paste->id_mask(f, ids);
      share_sum += static_cast<double>(cv::countNonZero(ids)) / static_cast<double>(ids.total());
    }
    const double measured = share_sum / kFrames;
    EXPECT_NEAR(measured, coverage, 0.02) << "target " << coverage;
    EXPECT_NEAR(paste->mean_coverage(), measured, 1e-9);
  }
}

TEST(PastedDisturbers, NoCoverageNoPatches) {
  auto paste = make(0);
  ASSERT_TRUE(paste) << paste.error().message;
  EXPECT_EQ(paste->patch_count(), 0);
  cv::Mat left(kHeight, kWidth, CV_8U, cv::Scalar(9)), right = left.clone(), ids;
  paste->paste(3, left, right, ids);
  EXPECT_EQ(cv::countNonZero(ids), 0);
  EXPECT_EQ(cv::countNonZero(left != 9), 0);
  EXPECT_EQ(cv::countNonZero(right != 9), 0);
}

TEST(PastedDisturbers, LeftAndRightHoldTheSameTextureOneDisparityApart) {
  auto paste = make(0.05, 3, 1);
  ASSERT_TRUE(paste) << paste.error().message;
  ASSERT_EQ(paste->patch_count(), 1);
  const cv::Size size = paste->size(0);
  cv::Mat left, right, ids;
  for (std::size_t f = 0; f < kFrames; f += 10) {
    left = cv::Mat::zeros(kHeight, kWidth, CV_8U);
    right = cv::Mat::zeros(kHeight, kWidth, CV_8U);
    paste->paste(f, left, right, ids);
    const PatchState& s = paste->state(f, 0);
    // A depth of 5-20 m.
    EXPECT_GE(s.disparity, std::floor(kFx * kBaseline / 20));
    EXPECT_LE(s.disparity, std::ceil(kFx * kBaseline / 5));
    const cv::Rect in_left(cv::Point(s.x, s.y), size);
    ASSERT_EQ(in_left & cv::Rect(0, 0, kWidth, kHeight), in_left);  // the patch stays inside the left image
    const cv::Rect in_right = (in_left - cv::Point(s.disparity, 0)) & cv::Rect(0, 0, kWidth, kHeight);
    ASSERT_FALSE(in_right.empty());
    const cv::Mat seen_left = left(in_right + cv::Point(s.disparity, 0));
    EXPECT_EQ(cv::countNonZero(seen_left != right(in_right)), 0) << "frame " << f;
    EXPECT_EQ(cv::countNonZero(ids(in_left) != 1), 0);
    EXPECT_EQ(cv::countNonZero(ids), in_left.area());
    cv::Scalar mean, stddev;
    cv::meanStdDev(left(in_left), mean, stddev);
    EXPECT_GT(stddev[0], 20) << "the patch must carry texture to track";
  }
}

TEST(PastedDisturbers, PatchesMoveOnTheirOwnAndTheSeedRepeatsThem) {
  auto a = make(0.25, 7);
  auto b = make(0.25, 7);
  auto c = make(0.25, 8);
  ASSERT_TRUE(a && b && c);
  ASSERT_EQ(a->patch_count(), 6);
  bool differs = false;
  for (int k = 0; k < a->patch_count(); ++k) {
    for (std::size_t f = 1; f < kFrames; ++f) {
      const PatchState& now = a->state(f, k);
      const PatchState& before = a->state(f - 1, k);
      EXPECT_EQ(now.x, b->state(f, k).x);
      EXPECT_EQ(now.y, b->state(f, k).y);
      EXPECT_EQ(now.disparity, b->state(f, k).disparity);
      differs = differs || now.x != c->state(f, k).x;
      // 3-10 px per frame of its own (a bounce can fold part of a step back; rounding adds a pixel).
      const double step = std::hypot(now.x - before.x, now.y - before.y);
      EXPECT_LE(step, 11.5);
    }
    const PatchState& first = a->state(0, k);
    const PatchState& last = a->state(kFrames - 1, k);
    EXPECT_GT(std::hypot(last.x - first.x, last.y - first.y) + std::abs(last.disparity - first.disparity), 0);
  }
  EXPECT_TRUE(differs);
}

TEST(PastedDisturbers, RefusesBadOptions) {
  EXPECT_FALSE(make(0.95));
  EXPECT_FALSE(make(-0.1));
  EXPECT_FALSE(make(0.2, 1, 0));
  PasteOptions o;
  EXPECT_FALSE(PastedDisturbers::create(o, kWidth, kHeight, 0, kBaseline, kFrames));
}

}  // namespace
}  // namespace ravon::kitti_filter
