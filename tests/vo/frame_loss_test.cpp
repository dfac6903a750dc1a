// Camera packet loss reaches the VO as whole pairs missing (the driver never delivers a partial image:
// aravis_loopback_tests PacketLoss): the VO must go on across those gaps and still measure the motion.
#include <gtest/gtest.h>

#include <vector>

#include "synthetic.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::vo {
namespace {

TEST(FrameLoss, TracksOnAcrossMissingPairsAndMeasuresTheWholeMotion) {
  const hal::StereoCalibration calibration = test::rectified_calibration();
  const StereoGeometry geometry = test::geometry_of(calibration);
  test::PlaneScene scene;
  scene.far_texture = test::random_texture({geometry.width, geometry.height}, 31);
  scene.near_texture = test::random_texture({geometry.width, geometry.height}, 32);
  auto odometry = StereoOdometry::create(calibration);
  ASSERT_TRUE(odometry) << odometry.error().message;

  // 30 frame times at 4 cm each; about one pair in five lost, up to three in a row.
  const std::vector<bool> lost{false, false, true,  false, false, false, true,  true, false, false,
                               false, true,  false, false, false, false, true,  true, true,  false,
                               false, false, true,  false, false, false, false, true, false, false};
  const double step_m = 0.04;
  cv::Mat left, right;
  StepResult last;
  int last_delivered = 0;
  for (int i = 0; i < static_cast<int>(lost.size()); ++i) {
    if (lost[static_cast<std::size_t>(i)]) continue;
    test::render(scene, geometry, i * step_m, left, right);
    last = odometry->step(left, right, static_cast<std::uint64_t>(i));
    ASSERT_TRUE(last.ok) << "frame " << i << " after a gap: " << to_string(last.failure);
    last_delivered = i;
  }
  EXPECT_NEAR(last.camera_pose.translation().x(), last_delivered * step_m, 0.015);
  EXPECT_NEAR(last.camera_pose.translation().y(), 0.0, 0.01);
  EXPECT_NEAR(last.camera_pose.translation().z(), 0.0, 0.02);
}

}  // namespace
}  // namespace ravon::vo
