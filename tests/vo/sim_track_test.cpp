// The simulated ~20 m track without disturbers (mocks/sim), against the simulator's ground truth.
#include <gtest/gtest.h>

#include "mocks/sim/world.hpp"
#include "trajectory_metrics.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::vo {
namespace {

TEST(SimTrack, Track20WithoutDisturbersMeetsTheBar) {
  mocks::sim::SimConfig config;
  config.scenario = mocks::sim::Scenario::kTrack20;
  config.disturbers.coverage = 0;
  auto world = mocks::sim::SimWorld::create(config);
  if (!world && world.error().code == hal::ErrorCode::kDisconnected) {
    GTEST_SKIP() << "no offscreen OpenGL here: " << world.error().message;
  }
  ASSERT_TRUE(world) << world.error().message;
  auto odometry = StereoOdometry::create((*world)->calibration());
  ASSERT_TRUE(odometry) << odometry.error().message;
  eval::Trajectory estimate, truth;
  int failures = 0;
  while (true) {
    auto frame = (*world)->next_frame();
    if (!frame && frame.error().code == hal::ErrorCode::kEndOfStream) break;
    ASSERT_TRUE(frame) << frame.error().message;
    const StepResult result = odometry->step(frame->stereo);
    failures += result.ok ? 0 : 1;
    estimate.push_back(result.vehicle_pose);
    truth.push_back(frame->truth.world_from_vehicle);
  }
  const eval::TrajectoryMetrics m = eval::evaluate(estimate, truth);
  std::printf(
      "sim track20: %d frames, %.2f m, drift %.3f %%, mean deviation %.3f m, ATE %.3f m, %d failures\n",
      m.frames, m.path_length_m, m.end_drift_percent, m.mean_deviation_m, m.ate_rmse_m, failures);
  EXPECT_GT(m.path_length_m, 15.0);
  EXPECT_EQ(failures, 0);
  EXPECT_LE(m.end_drift_percent, 0.5);
  EXPECT_LE(m.mean_deviation_m, 0.05);
}

}  // namespace
}  // namespace ravon::vo
