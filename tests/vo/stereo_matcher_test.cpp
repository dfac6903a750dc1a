#include "vo/stereo_matcher.hpp"

#include <gtest/gtest.h>

#include "synthetic.hpp"
#include "vo/feature_detector.hpp"

namespace ravon::vo {
namespace {

TEST(StereoMatcher, GivesTheKnownDisparityOfASimulatedScene) {
  const auto calibration = test::rectified_calibration();
  const StereoGeometry g = test::geometry_of(calibration);
  test::PlaneScene scene;
  scene.far_texture = test::random_texture({g.width, g.height}, 3);
  scene.near_texture = test::random_texture({g.width, g.height}, 4);
  cv::Mat left, right;
  test::render(scene, g, 0.0, left, right);

  TrackerParams tracker;
  ImagePyramid lp, rp;
  lp.build(left, tracker);
  rp.build(right, tracker);
  std::vector<cv::Point2f> points;
  FeatureDetector(DetectorParams{}, left.size()).refill(lp, points);
  StereoMatcher matcher(StereoParams{}, tracker, g);
  std::vector<StereoObservation> obs;
  std::vector<std::uint8_t> ok;
  matcher.match(lp, rp, points, {}, 0.0, obs, ok);

  const double far_d = g.focal_baseline() / scene.far_z, near_d = g.focal_baseline() / scene.near_z;
  int matched = 0, checked = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = static_cast<double>(points[i].x), y = static_cast<double>(points[i].y);
    const bool upper = y < g.height / 2.0;
    // Windows that straddle the seam between the planes, or reach the border, see two disparities.
    if (std::abs(y - g.height / 2.0) < 12 || x < 15 + near_d || x > g.width - 15) continue;
    ++checked;
    if (!ok[i]) continue;
    ++matched;
    const double expected = upper ? far_d : near_d;
    EXPECT_NEAR(obs[i].u_left - obs[i].u_right, expected, 0.1) << points[i];
    EXPECT_NEAR(obs[i].v, y, 1e-6);
    const Eigen::Vector3d p = g.triangulate(obs[i], 0.0);
    EXPECT_NEAR(p.z(), upper ? scene.far_z : scene.near_z, (upper ? scene.far_z : scene.near_z) * 0.01);
  }
  ASSERT_GT(checked, 100);
  EXPECT_GT(matched, static_cast<int>(0.8 * checked));
}

TEST(StereoMatcher, DropsPointsOutsideTheTrustedDepthRange) {
  const StereoGeometry g = test::geometry_of(test::rectified_calibration());
  test::PlaneScene scene;
  scene.far_texture = test::random_texture({g.width, g.height}, 5);
  scene.near_texture = test::random_texture({g.width, g.height}, 6);
  scene.far_z = 200 * g.baseline;  // beyond max_depth_baselines: its disparity is not trusted
  cv::Mat left, right;
  test::render(scene, g, 0.0, left, right);
  TrackerParams tracker;
  ImagePyramid lp, rp;
  lp.build(left, tracker);
  rp.build(right, tracker);
  std::vector<cv::Point2f> points;
  FeatureDetector(DetectorParams{}, left.size()).refill(lp, points);
  StereoMatcher matcher(StereoParams{}, tracker, g);
  std::vector<StereoObservation> obs;
  std::vector<std::uint8_t> ok;
  matcher.match(lp, rp, points, {}, 0.0, obs, ok);
  int far_kept = 0, near_kept = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!ok[i]) continue;
    (static_cast<double>(points[i].y) < g.height / 2.0 - 12 ? far_kept : near_kept) += 1;
  }
  EXPECT_EQ(far_kept, 0);
  EXPECT_GT(near_kept, 50);
  EXPECT_GT(matcher.depth_sigma(20.0), matcher.depth_sigma(10.0) * 3.9);  // grows with depth squared
}

}  // namespace
}  // namespace ravon::vo
