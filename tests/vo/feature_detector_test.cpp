#include "vo/feature_detector.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "synthetic.hpp"

namespace ravon::vo {
namespace {

TEST(FeatureDetector, SpreadsCornersOverEveryBucketAndKeepsTheirDistance) {
  const cv::Mat image = test::random_texture({640, 240}, 9);
  ImagePyramid pyramid;
  pyramid.build(image, TrackerParams{});
  DetectorParams params;
  FeatureDetector detector(params, image.size());
  std::vector<cv::Point2f> points;
  const int added = detector.refill(pyramid, points);
  EXPECT_GT(added, 0.9 * params.bucket_cols * params.bucket_rows * params.features_per_bucket);
  std::vector<int> per_bucket(static_cast<std::size_t>(detector.bucket_count()), 0);
  for (const auto& p : points) ++per_bucket[static_cast<std::size_t>(detector.bucket_of(p))];
  for (int n : per_bucket) {
    EXPECT_LE(n, params.features_per_bucket);
    EXPECT_GE(n, params.features_per_bucket * 2 / 3);  // border buckets lose some area to the margin
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      ASSERT_GE(cv::norm(points[i] - points[j]), params.min_distance_px - 1e-3);
    }
  }
}

TEST(FeatureDetector, RefillsOnlyTheBucketsThatLostTracks) {
  const cv::Mat image = test::random_texture({640, 240}, 10);
  ImagePyramid pyramid;
  pyramid.build(image, TrackerParams{});
  DetectorParams params;
  FeatureDetector detector(params, image.size());
  std::vector<cv::Point2f> points;
  detector.refill(pyramid, points);
  // Lose every track of bucket 0.
  std::vector<cv::Point2f> survivors;
  for (const auto& p : points) {
    if (detector.bucket_of(p) != 0) survivors.push_back(p);
  }
  const std::vector<cv::Point2f> before = survivors;
  const int added = detector.refill(pyramid, survivors);
  EXPECT_GT(added, 0);
  EXPECT_LE(added, params.features_per_bucket);
  ASSERT_EQ(survivors.size(), before.size() + static_cast<std::size_t>(added));
  EXPECT_TRUE(std::equal(before.begin(), before.end(), survivors.begin()));
  for (std::size_t i = before.size(); i < survivors.size(); ++i)
    EXPECT_EQ(detector.bucket_of(survivors[i]), 0);
  EXPECT_EQ(detector.refill(pyramid, survivors), 0);  // nothing lost, nothing added
}

TEST(FeatureDetector, ItsResponsePeaksWhereOpenCvsHarrisPeaks) {
  cv::Mat image(120, 160, CV_8U, cv::Scalar(40));
  cv::rectangle(image, cv::Rect(40, 30, 50, 40), cv::Scalar(220), cv::FILLED);
  ImagePyramid pyramid;
  pyramid.build(image, TrackerParams{});
  FeatureDetector detector(DetectorParams{}, image.size());
  detector.compute_response(pyramid);
  cv::Mat harris;
  cv::cornerHarris(image, harris, 3, 3, DetectorParams{}.harris_k);
  cv::Point ours, theirs;
  cv::minMaxLoc(detector.response(), nullptr, nullptr, nullptr, &ours);
  cv::minMaxLoc(harris, nullptr, nullptr, nullptr, &theirs);
  EXPECT_LE(cv::norm(ours - theirs), 1.5) << ours << " vs " << theirs;
}

TEST(FeatureDetector, FindsNothingInAFlatImage) {
  const cv::Mat flat(100, 100, CV_8U, cv::Scalar(128));
  ImagePyramid pyramid;
  pyramid.build(flat, TrackerParams{});
  FeatureDetector detector(DetectorParams{}, flat.size());
  std::vector<cv::Point2f> points;
  EXPECT_EQ(detector.refill(pyramid, points), 0);
}

}  // namespace
}  // namespace ravon::vo
