#include "vo/preemptive_ransac.hpp"

#include <gtest/gtest.h>

#include "synthetic.hpp"
#include "vo/pose_refiner.hpp"

namespace ravon::vo {
namespace {

TEST(PreemptiveRansac, FindsTheMotionWithHalfTheDataOutliers) {
  const StereoGeometry g = test::geometry_of(test::rectified_calibration());
  const Eigen::Isometry3d truth = test::make_motion(3.0, 0.5, {0.05, 0.01, 0.9});
  const auto c = test::make_correspondences(g, truth, 300, 0.2, 0.5, 0.0, 11);
  RansacParams params;
  PreemptiveRansac ransac(params, g);
  const RansacResult result = ransac.estimate(c, 0.0);
  ASSERT_TRUE(result.found);
  EXPECT_EQ(result.hypotheses_scored, params.hypotheses);
  // The winner comes from three noisy points: close, not exact.
  EXPECT_LT((result.motion.translation() - truth.translation()).norm(), 0.1);
  EXPECT_LT(Eigen::AngleAxisd(result.motion.linear() * truth.linear().transpose()).angle() * test::kDegPerRad,
            0.5);

  std::vector<std::uint8_t> inlier;
  const int count = ransac.classify(c, result.motion, 0.0, inlier);
  // About half are outliers; the winner must explain most of the other half and few of the outliers.
  EXPECT_GT(count, 110);
  EXPECT_LT(count, 180);

  // Refined on its inliers, the motion is accurate.
  const RefineResult refined = PoseRefiner(RefineParams{}, g).refine(c, inlier, result.motion, 0.0, false);
  ASSERT_TRUE(refined.ok);
  EXPECT_LT((refined.motion.translation() - truth.translation()).norm(), 0.01);
  EXPECT_LT(
      Eigen::AngleAxisd(refined.motion.linear() * truth.linear().transpose()).angle() * test::kDegPerRad,
      0.03);
}

TEST(PreemptiveRansac, IsRepeatableWithTheSameSeed) {
  const StereoGeometry g = test::geometry_of(test::rectified_calibration());
  const auto c = test::make_correspondences(g, test::make_motion(1.0, 0, {0, 0, 0.5}), 200, 0.3, 0.3, 0.0, 5);
  PreemptiveRansac a(RansacParams{}, g), b(RansacParams{}, g);
  const RansacResult ra = a.estimate(c, 0.0), rb = b.estimate(c, 0.0);
  ASSERT_TRUE(ra.found && rb.found);
  EXPECT_EQ(ra.motion.matrix(), rb.motion.matrix());
}

TEST(PreemptiveRansac, NeedsAtLeastThreeCorrespondences) {
  const StereoGeometry g = test::geometry_of(test::rectified_calibration());
  auto c = test::make_correspondences(g, Eigen::Isometry3d::Identity(), 2, 0.0, 0.0, 0.0, 1);
  PreemptiveRansac ransac(RansacParams{}, g);
  EXPECT_FALSE(ransac.estimate(c, 0.0).found);
}

}  // namespace
}  // namespace ravon::vo
