#include "vo/pose_refiner.hpp"

#include <gtest/gtest.h>

#include "synthetic.hpp"
#include "vo/disparity_offset_estimator.hpp"

namespace ravon::vo {
namespace {

double rotation_error_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle() * test::kDegPerRad;
}

TEST(PoseRefiner, ImprovesOnTheClosedFormAlignmentUnderPixelNoise) {
  const StereoGeometry g = test::geometry_of(test::rectified_calibration());
  const Eigen::Isometry3d truth = test::make_motion(2.0, -0.5, {0.02, -0.01, 1.0});
  const auto c = test::make_correspondences(g, truth, 300, 0.3, 0.0, 0.0, 21);
  const std::vector<std::uint8_t> all(c.size(), 1);
  PoseRefiner refiner(RefineParams{}, g);
  const RefineResult r = refiner.refine(c, all, Eigen::Isometry3d::Identity(), 0.0, false);
  ASSERT_TRUE(r.ok);
  EXPECT_LT((r.motion.translation() - truth.translation()).norm(), 0.01);
  EXPECT_LT(rotation_error_deg(r.motion, truth), 0.02);
  EXPECT_GT(r.rms_px, 0.2);  // the noise is there and is reported
  EXPECT_LT(r.rms_px, 0.5);
}

TEST(PoseRefiner, EstimatesAStereoDisparityBiasFromTheImagesAlone) {
  const StereoGeometry g = test::geometry_of(test::rectified_calibration());
  const Eigen::Isometry3d truth = test::make_motion(1.0, 0.0, {0.0, 0.0, 1.2});
  const double bias = 0.3;
  const auto c = test::make_correspondences(g, truth, 400, 0.1, 0.0, bias, 31);
  const std::vector<std::uint8_t> all(c.size(), 1);
  PoseRefiner refiner(RefineParams{}, g);

  const RefineResult biased = refiner.refine(c, all, Eigen::Isometry3d::Identity(), 0.0, false);
  const RefineResult corrected = refiner.refine(c, all, Eigen::Isometry3d::Identity(), 0.0, true);
  ASSERT_TRUE(biased.ok && corrected.ok);
  EXPECT_NEAR(corrected.disparity_offset, bias, 0.05);
  EXPECT_GT(corrected.offset_information, 0.0);
  // Ignoring the bias makes the path too long; estimating it removes most of that error.
  const double biased_error = std::abs(biased.motion.translation().norm() - truth.translation().norm());
  const double corrected_error = std::abs(corrected.motion.translation().norm() - truth.translation().norm());
  EXPECT_GT(biased.motion.translation().norm(), truth.translation().norm());
  EXPECT_LT(corrected_error, 0.3 * biased_error);
}

TEST(PoseRefiner, AStandingCameraSaysNothingAboutTheOffset) {
  const StereoGeometry g = test::geometry_of(test::rectified_calibration());
  const auto c = test::make_correspondences(g, Eigen::Isometry3d::Identity(), 200, 0.0, 0.0, 0.0, 41);
  const std::vector<std::uint8_t> all(c.size(), 1);
  PoseRefiner refiner(RefineParams{}, g);
  const RefineResult r = refiner.refine(c, all, Eigen::Isometry3d::Identity(), 0.0, true);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(r.offset_information, 1.0);
}

TEST(DisparityOffsetEstimator, AveragesByInformationOverItsWindow) {
  DisparityOffsetEstimator estimator(3, 1e3);  // a negligible prior
  estimator.add(1.0, 100);
  EXPECT_NEAR(estimator.value(), 1.0, 1e-3);
  estimator.add(0.0, 300);
  EXPECT_NEAR(estimator.value(), 0.25, 1e-3);
  estimator.add(0.0, 100);
  estimator.add(0.0, 100);  // the first sample falls out of the window
  EXPECT_NEAR(estimator.value(), 0.0, 1e-3);
  estimator.add(std::nan(""), 100);  // ignored
  EXPECT_NEAR(estimator.value(), 0.0, 1e-3);
}

TEST(DisparityOffsetEstimator, AWeakFrameBarelyMovesAStrongPrior) {
  DisparityOffsetEstimator estimator(10, 0.1);  // prior information 100
  estimator.add(1.0, 1.0);
  EXPECT_LT(estimator.value(), 0.02);
}

}  // namespace
}  // namespace ravon::vo
