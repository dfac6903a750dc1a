// The wheel trajectory chains the frames' deltas, skips vision-only frames, and its poses round-trip through
// a TUM file written as they come.
#include "odometry_input/wheel_trajectory.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <numbers>
#include <vector>

#include "trajectory_io.hpp"

namespace ravon::odometry_input {
namespace {

FramePrior turn(double forward_m, double yaw_rad) {
  FramePrior p;
  p.reason = NoPrior::kNone;
  p.delta = vo::OdometryDelta{};
  p.delta->forward_m = forward_m;
  p.delta->yaw_rad = yaw_rad;
  return p;
}

TEST(WheelTrajectory, ChainsTheDeltasAndSkipsFramesWithoutOne) {
  WheelTrajectory trajectory;
  std::vector<Eigen::Isometry3d> poses;
  const auto add = [&](const FramePrior& prior) {
    if (auto pose = trajectory.add(prior)) poses.push_back(*pose);
  };
  add(FramePrior{});  // the origin needs no delta
  // Four quarter turns of 1 m steps: a square back to the start.
  for (int i = 1; i <= 4; ++i) {
    add(turn(1, std::numbers::pi / 2));
    if (i == 2) {
      FramePrior silent;
      silent.reason = NoPrior::kSilent;
      EXPECT_FALSE(trajectory.add(silent));
    }
  }
  ASSERT_EQ(poses.size(), 5u);
  EXPECT_EQ(trajectory.poses(), 5u);
  EXPECT_EQ(trajectory.skipped(), 1u);
  EXPECT_NEAR(poses[1].translation().x(), 1, 1e-12);
  EXPECT_NEAR(poses[2].translation().y(), 1, 1e-12);
  EXPECT_NEAR(poses.back().translation().norm(), 0, 1e-12);
  EXPECT_TRUE(poses.back().rotation().isIdentity(1e-12));
}

TEST(WheelTrajectory, WritesTumInTheCamerasFrame) {
  Eigen::Isometry3d vehicle_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  vehicle_from_camera.linear() = r;
  WheelTrajectory trajectory(TrajectoryFrame::kLeftCamera, vehicle_from_camera);
  const auto file = std::filesystem::temp_directory_path() / ("wheels_" + std::to_string(getpid()) + ".tum");
  auto writer = eval::TrajectoryWriter::open(file, eval::TrajectoryFormat::kTum);
  ASSERT_TRUE(writer) << writer.error().message;
  const std::optional<Eigen::Isometry3d> origin = trajectory.add(FramePrior{});
  const std::optional<Eigen::Isometry3d> moved = trajectory.add(turn(0.5, 0));
  ASSERT_TRUE(origin && moved);
  // Forward for the vehicle is +z for the camera.
  EXPECT_NEAR(moved->translation().z(), 0.5, 1e-12);
  EXPECT_NEAR(moved->translation().x(), 0, 1e-12);

  writer->append(1'000'000'000, *origin);
  writer->append(1'100'000'000, *moved);
  ASSERT_TRUE(writer->close());
  auto read = eval::read_trajectory(file);
  std::filesystem::remove(file);
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_EQ(read->t_ns.size(), 2u);
  EXPECT_NEAR(static_cast<double>(read->t_ns[1]), 1.1e9, 1e3);
  EXPECT_NEAR(read->poses[1].translation().z(), 0.5, 1e-6);
}

}  // namespace
}  // namespace ravon::odometry_input
