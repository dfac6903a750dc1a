#include "local_map/dense_stereo.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <random>

#include "local_map/flow_mask.hpp"

namespace ravon::local_map {
namespace {

constexpr int kWidth = 640, kHeight = 480;
constexpr int kDisparity = 32;  // full resolution
const RectifiedStereo kCamera{500, 500, 319.5, 239.5, 0.3};

// A fronto-parallel textured plane: the right image is the left one moved by the disparity.
void textured_pair(cv::Mat& left, cv::Mat& right) {
  cv::Mat noise(kHeight / 4, (kWidth + kDisparity) / 4, CV_8UC1);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat texture;
  cv::resize(noise, texture, cv::Size(kWidth + kDisparity, kHeight), 0, 0, cv::INTER_CUBIC);
  left = texture(cv::Rect(0, 0, kWidth, kHeight)).clone();
  right = texture(cv::Rect(kDisparity, 0, kWidth, kHeight)).clone();
}

cv::Point2d project(const Eigen::Vector3f& point) {
  const Eigen::Vector3d p = point.cast<double>();
  return {kCamera.fx * p.x() / p.z() + kCamera.cx, kCamera.fy * p.y() / p.z() + kCamera.cy};
}

TEST(DenseStereo, APlaneComesBackAtItsDepth) {
  cv::Mat left, right;
  textured_pair(left, right);
  DenseStereo stereo(DenseStereoParams{}, kCamera);
  std::vector<Eigen::Vector3f> points;
  stereo.compute(left, right, cv::Mat(), points);

  const double depth = kCamera.fx * kCamera.baseline_m / kDisparity;
  // Half resolution, every second pixel, less the left border the search range leaves unmatched.
  ASSERT_GT(points.size(), static_cast<std::size_t>((kWidth / 4 - 32) * (kHeight / 4) * 8 / 10));
  const auto near_depth = std::count_if(points.begin(), points.end(), [&](const Eigen::Vector3f& p) {
    return std::abs(static_cast<double>(p.z()) - depth) < 0.02 * depth;
  });
  EXPECT_GT(near_depth, static_cast<long>(points.size()) * 95 / 100);
  for (const Eigen::Vector3f& p : points) {
    const cv::Point2d uv = project(p);
    ASSERT_GE(uv.x, -1);
    ASSERT_LE(uv.x, kWidth);
    ASSERT_GE(uv.y, -1);
    ASSERT_LE(uv.y, kHeight);
  }
}

TEST(DenseStereo, NoPointComesFromAroundAWrongFlowTrack) {
  cv::Mat left, right;
  textured_pair(left, right);
  const std::vector<cv::Point2f> wrong_flow{{400, 200}, {430, 260}, {150, 400}};
  FlowMaskParams params;
  cv::Mat exclude;
  wrong_flow_mask(left.size(), wrong_flow, params, exclude);
  DenseStereo stereo(DenseStereoParams{}, kCamera);
  std::vector<Eigen::Vector3f> points;
  stereo.compute(left, right, exclude, points);

  ASSERT_GT(points.size(), 1000u);
  for (const Eigen::Vector3f& p : points) {
    const cv::Point2d uv = project(p);
    for (const cv::Point2f& track : wrong_flow)
      // A sample point's reduced pixel spans 2 px of the full image.
      ASSERT_GT(std::hypot(uv.x - static_cast<double>(track.x), uv.y - static_cast<double>(track.y)),
                params.margin_px - 2.0)
          << "a point at " << uv << " near the wrong-flow track at " << track;
  }
  // And the discs are no bigger than asked: points come from just outside them.
  const auto just_outside = std::count_if(points.begin(), points.end(), [&](const Eigen::Vector3f& p) {
    const cv::Point2d uv = project(p);
    const double r = std::hypot(uv.x - 400, uv.y - 200);
    return r < params.margin_px + 6.0;
  });
  EXPECT_GT(just_outside, 5);
}

TEST(FlowMask, DisabledMaskingExcludesNothing) {
  cv::Mat exclude(10, 10, CV_8UC1, cv::Scalar(255));
  FlowMaskParams params;
  params.enabled = false;
  const std::vector<cv::Point2f> wrong_flow{{5, 5}};
  wrong_flow_mask(cv::Size(640, 480), wrong_flow, params, exclude);
  EXPECT_TRUE(exclude.empty());
}

}  // namespace
}  // namespace ravon::local_map
