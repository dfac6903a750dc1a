// Images of the simulated world: deterministic per seed, stereo-consistent with the depth buffer, and
// distorted exactly as the calibration says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "mocks/sim/world.hpp"
#include "sim_test_config.hpp"

namespace ravon::mocks::sim {
namespace {

cv::Mat as_mat(const hal::Image& image) {
  return cv::Mat(image.height(), image.width(), CV_8U, const_cast<std::uint8_t*>(image.data()),
                 image.stride());
}

std::unique_ptr<SimWorld> make_world(const SimConfig& config) {
  auto world = SimWorld::create(config);
  EXPECT_TRUE(world) << world.error().message;
  return world ? std::move(*world) : nullptr;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && std::equal(a.datastart, a.dataend, b.datastart);
}

TEST(SimWorld, SameSeedGivesIdenticalOutputAndAnotherSeedDoesNot) {
  SimConfig config = testing::small_config(11);
  config.disturbers.coverage = 0.2;
  auto first = make_world(config);
  auto second = make_world(config);
  config.seed = 12;
  auto other = make_world(config);
  ASSERT_TRUE(first && second && other);
  for (int i = 0; i < 3; ++i) {
    auto a = first->next_frame();
    auto b = second->next_frame();
    auto c = other->next_frame();
    ASSERT_TRUE(a && b && c);
    EXPECT_TRUE(same(as_mat(a->stereo.left.image), as_mat(b->stereo.left.image))) << "frame " << i;
    EXPECT_TRUE(same(as_mat(a->stereo.right.image), as_mat(b->stereo.right.image))) << "frame " << i;
    EXPECT_TRUE(same(a->truth.depth_m, b->truth.depth_m)) << "frame " << i;
    EXPECT_TRUE(same(a->truth.object_id, b->truth.object_id)) << "frame " << i;
    EXPECT_FALSE(same(as_mat(a->stereo.left.image), as_mat(c->stereo.left.image))) << "frame " << i;
    EXPECT_EQ(a->stereo.left.stamps.host_arrival, b->stereo.left.stamps.host_arrival);
  }
  const auto& wheels_a = first->wheels().samples();
  const auto& wheels_b = second->wheels().samples();
  const auto& wheels_c = other->wheels().samples();
  ASSERT_EQ(wheels_a.size(), wheels_b.size());
  bool differs = false;
  for (std::size_t i = 0; i < wheels_a.size(); ++i) {
    EXPECT_EQ(wheels_a[i].ticks, wheels_b[i].ticks);
    EXPECT_EQ(wheels_a[i].steering_rad, wheels_b[i].steering_rad);
    EXPECT_EQ(wheels_a[i].stamps.host_arrival, wheels_b[i].stamps.host_arrival);
    differs |= i < wheels_c.size() && wheels_a[i].stamps.host_arrival != wheels_c[i].stamps.host_arrival;
  }
  EXPECT_TRUE(differs) << "another seed should give other wheel jitter";
}

// Sub-pixel disparity at a left pixel by SAD block matching along the row, around a first guess.
double match_disparity(const cv::Mat& left, const cv::Mat& right, int u, int v, double guess) {
  constexpr int kHalf = 4;
  const int centre = static_cast<int>(std::lround(guess));
  std::vector<double> costs;
  for (int d = centre - 3; d <= centre + 3; ++d) {
    double cost = 0;
    for (int dy = -kHalf; dy <= kHalf; ++dy)
      for (int dx = -kHalf; dx <= kHalf; ++dx)
        cost += std::abs(int{left.at<std::uint8_t>(v + dy, u + dx)} -
                         int{right.at<std::uint8_t>(v + dy, u + dx - d)});
    costs.push_back(cost);
  }
  const auto best = static_cast<int>(std::min_element(costs.begin() + 1, costs.end() - 1) - costs.begin());
  const double a = costs[static_cast<std::size_t>(best - 1)];
  const double b = costs[static_cast<std::size_t>(best)];
  const double c = costs[static_cast<std::size_t>(best + 1)];
  const double denominator = a - 2 * b + c;
  const double offset = denominator > 0 ? 0.5 * (a - c) / denominator : 0.0;
  return centre - 3 + best + offset;
}

TEST(SimWorld, StereoDisparityMatchesDepthBuffer) {
  SimConfig config = testing::small_config(5);
  config.rig.width = 320;
  config.rig.height = 240;
  config.rig.fx = config.rig.fy = 250;
  config.rig.cx = 159.5;
  config.rig.cy = 119.5;
  config.sensor.noise_sigma = 0;
  auto world = make_world(config);
  ASSERT_TRUE(world);
  auto frame = world->next_frame();
  ASSERT_TRUE(frame);
  const cv::Mat left = as_mat(frame->stereo.left.image);
  const cv::Mat right = as_mat(frame->stereo.right.image);
  const cv::Mat& depth = frame->truth.depth_m;
  cv::Mat gx, gy;
  cv::Sobel(left, gx, CV_32F, 1, 0);
  cv::Sobel(left, gy, CV_32F, 0, 1);
  std::vector<double> errors;
  for (int v = 10; v < left.rows - 10; v += 2) {
    for (int u = 40; u < left.cols - 10; u += 2) {
      const double z = static_cast<double>(depth.at<float>(v, u));
      if (!std::isfinite(z)) continue;
      // Textured, and on one surface across the block (no depth edge).
      double low = z, high = z;
      for (int dy = -4; dy <= 4; ++dy)
        for (int dx = -4; dx <= 4; ++dx) {
          low = std::min(low, static_cast<double>(depth.at<float>(v + dy, u + dx)));
          high = std::max(high, static_cast<double>(depth.at<float>(v + dy, u + dx)));
        }
      if (high - low > 0.05 * z || std::abs(gx.at<float>(v, u)) + std::abs(gy.at<float>(v, u)) < 40) continue;
      const double expected = config.rig.fx * config.rig.baseline_m / z;
      if (u - expected - 8 < 0) continue;
      errors.push_back(std::abs(match_disparity(left, right, u, v, expected) - expected));
    }
  }
  ASSERT_GT(errors.size(), 200u);
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.2) << "median disparity error";
  EXPECT_LT(errors[errors.size() * 8 / 10], 0.5) << "80th percentile disparity error";
}

TEST(SimWorld, DistortedImagesRectifyBackToThePinholeView) {
  SimConfig config = testing::small_config(3);
  config.rig.width = 320;
  config.rig.height = 240;
  config.rig.fx = config.rig.fy = 250;
  config.rig.cx = 161.2;
  config.rig.cy = 118.7;
  config.sensor.noise_sigma = 0;
  auto pinhole_world = make_world(config);
  config.rig.distortion = {-0.25, 0.06, 0.001, -0.0015, 0.0};
  auto distorted_world = make_world(config);
  ASSERT_TRUE(pinhole_world && distorted_world);
  const hal::StereoCalibration& calibration = distorted_world->calibration();
  EXPECT_FALSE(calibration.rectified);
  EXPECT_EQ(calibration.left.model, hal::DistortionModel::kRadialTangential);
  EXPECT_TRUE(pinhole_world->calibration().rectified);
  auto pinhole = pinhole_world->next_frame();
  auto distorted = distorted_world->next_frame();
  ASSERT_TRUE(pinhole && distorted);
  // Truth is in the pinhole view (rendered on a larger canvas, so equal up to rasterisation round-off).
  cv::Mat pinhole_depth = pinhole->truth.depth_m.clone();
  cv::Mat distorted_depth = distorted->truth.depth_m.clone();
  pinhole_depth.setTo(0, pinhole_depth > 1e30);  // sky
  distorted_depth.setTo(0, distorted_depth > 1e30);
  cv::Mat depth_difference;
  cv::absdiff(pinhole_depth, distorted_depth, depth_difference);
  EXPECT_GT(cv::countNonZero(depth_difference <= 0.01 * pinhole_depth), 0.99 * 320 * 240);

  const hal::CameraIntrinsics& k = calibration.left;
  const cv::Matx33d camera(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const cv::Mat coefficients(5, 1, CV_64F, const_cast<double*>(k.distortion.data()));
  cv::Mat map_x, map_y, rectified;
  cv::initUndistortRectifyMap(camera, coefficients, cv::noArray(), camera, cv::Size(k.width, k.height),
                              CV_32FC1, map_x, map_y);
  const cv::Mat raw = as_mat(distorted->stereo.left.image);
  cv::remap(raw, rectified, map_x, map_y, cv::INTER_LINEAR);
  const cv::Mat reference = as_mat(pinhole->stereo.left.image);
  EXPECT_GT(cv::norm(raw, reference, cv::NORM_L1) / static_cast<double>(raw.total()), 5.0)
      << "the distortion must show";
  // Compare patches near the corners, where the distortion moved pixels most.
  for (const cv::Point corner :
       {cv::Point(20, 20), cv::Point(236, 20), cv::Point(20, 156), cv::Point(236, 156)}) {
    const cv::Rect patch(corner, cv::Size(64, 64));
    cv::Mat a, b;
    rectified(patch).convertTo(a, CV_64F);
    reference(patch).convertTo(b, CV_64F);
    const cv::Point2d shift = cv::phaseCorrelate(a, b);
    EXPECT_LT(std::hypot(shift.x, shift.y), 0.25) << "patch at " << corner;
    EXPECT_LT(cv::norm(a, b, cv::NORM_L1) / static_cast<double>(a.total()), 8.0) << "patch at " << corner;
  }
}

TEST(SimWorld, GainScalesTheImage) {
  SimConfig config = testing::small_config(9);
  config.sensor.noise_sigma = 0;
  config.sensor.gain_drift = 0;
  config.sensor.exposure_jumps = 0;
  config.rig.frame_rate_hz = 2;
  auto steady = make_world(config);
  config.sensor.gain_drift = 0.2;
  config.sensor.exposure_jumps = 4;
  auto varying = make_world(config);
  ASSERT_TRUE(steady && varying);
  double lowest = 10, highest = 0;
  for (std::size_t i = 0; i < steady->frame_count(); ++i) {
    auto a = steady->next_frame();
    auto b = varying->next_frame();
    ASSERT_TRUE(a && b);
    EXPECT_DOUBLE_EQ(a->truth.gain, 1.0);
    cv::Mat expected;
    as_mat(a->stereo.left.image).convertTo(expected, CV_8U, b->truth.gain);
    EXPECT_LT(cv::norm(expected, as_mat(b->stereo.left.image), cv::NORM_INF), 1.5) << "frame " << i;
    lowest = std::min(lowest, b->truth.gain);
    highest = std::max(highest, b->truth.gain);
  }
  EXPECT_GT(highest - lowest, 0.1) << "the gain should drift and jump over the drive";
}

TEST(SimWorld, MotionBlurSmearsTheImage) {
  SimConfig config = testing::small_config(4);
  config.sensor.noise_sigma = 0;
  config.rig.frame_rate_hz = 2;
  auto sharp = make_world(config);
  config.sensor.motion_blur_samples = 6;
  config.sensor.exposure_time_s = 0.06;
  auto blurred = make_world(config);
  ASSERT_TRUE(sharp && blurred);
  // Frame 8 (4 s) is mid-drive at full speed.
  for (int i = 0; i < 8; ++i) ASSERT_TRUE(sharp->next_frame() && blurred->next_frame());
  auto a = sharp->next_frame();
  auto b = blurred->next_frame();
  ASSERT_TRUE(a && b);
  const auto energy = [](const cv::Mat& image) {
    cv::Mat laplacian;
    cv::Laplacian(image, laplacian, CV_32F);
    return cv::norm(laplacian, cv::NORM_L2SQR);
  };
  EXPECT_LT(energy(as_mat(b->stereo.left.image)), 0.9 * energy(as_mat(a->stereo.left.image)));
  EXPECT_TRUE(same(a->truth.depth_m, b->truth.depth_m)) << "truth is at the exposure's middle";
}

}  // namespace
}  // namespace ravon::mocks::sim
