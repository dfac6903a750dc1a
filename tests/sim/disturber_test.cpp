// Disturbers: the coverage knob, the object-id mask and the true image motion used to score wrong flow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mocks/sim/flow_truth.hpp"
#include "mocks/sim/world.hpp"
#include "sim_test_config.hpp"

namespace ravon::mocks::sim {
namespace {

class CoverageKnob : public ::testing::TestWithParam<double> {};

// The share is steered from frame to frame, so it is checked as the mean over the first 8 s of a drive.
TEST_P(CoverageKnob, MeanMaskShareOverADriveIsWithinFivePointsOfTheSetting) {
  SimConfig config = testing::small_config(21);
  config.disturbers.coverage = GetParam();
  config.rig.frame_rate_hz = 5;
  auto world = SimWorld::create(config);
  ASSERT_TRUE(world) << world.error().message;
  double sum = 0;
  int frames = 0;
  for (; frames < 40; ++frames) {
    auto frame = (*world)->next_frame();
    ASSERT_TRUE(frame);
    sum += frame->truth.disturber_share;
    EXPECT_EQ(frame->truth.disturbers.size(), 8u);
  }
  EXPECT_NEAR(sum / frames, GetParam(), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Settings, CoverageKnob, ::testing::Values(0.1, 0.25, 0.4, 0.6));

TEST(SimDisturbers, ZeroCoverageMeansNoDisturbers) {
  auto world = SimWorld::create(testing::small_config(21));
  ASSERT_TRUE(world);
  auto frame = (*world)->next_frame();
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->truth.disturbers.empty());
  EXPECT_EQ(cv::countNonZero(frame->truth.object_id), 0);
}

TEST(SimDisturbers, MaskIdsNameDisturbersOfEveryKind) {
  SimConfig config = testing::small_config(22);
  config.disturbers.coverage = 0.4;
  auto world = SimWorld::create(config);
  ASSERT_TRUE(world);
  std::vector<int> seen(9, 0);
  for (int i = 0; i < 20; ++i) {
    auto frame = (*world)->next_frame();
    ASSERT_TRUE(frame);
    for (int v = 0; v < frame->truth.object_id.rows; ++v)
      for (int u = 0; u < frame->truth.object_id.cols; ++u) {
        const int id = frame->truth.object_id.at<std::uint8_t>(v, u);
        ASSERT_LE(id, 8);
        ++seen[static_cast<std::size_t>(id)];
      }
    for (std::size_t k = 0; k < frame->truth.disturbers.size(); ++k)
      EXPECT_EQ(frame->truth.disturbers[k].id, k + 1);
  }
  std::vector<bool> kind_seen(4, false);
  auto frame = (*world)->next_frame();
  ASSERT_TRUE(frame);
  for (std::size_t k = 0; k < 8; ++k)
    if (seen[k + 1] > 0) kind_seen[static_cast<std::size_t>(frame->truth.disturbers[k].kind)] = true;
  for (std::size_t kind = 0; kind < 4; ++kind)
    EXPECT_TRUE(kind_seen[kind]) << to_string(static_cast<DisturberKind>(kind)) << " never visible";
}

// A pixel moved by pixel_motion must land where the next frame's depth buffer sees the same surface.
TEST(SimFlowTruth, PredictedMotionAgreesWithTheNextFramesDepth) {
  SimConfig config = testing::small_config(23);
  config.disturbers.coverage = 0.3;
  auto created = SimWorld::create(config);
  ASSERT_TRUE(created);
  SimWorld& world = **created;
  const hal::CameraIntrinsics& k = world.calibration().left;
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(world.next_frame());  // well into the drive, at speed
  auto previous = world.next_frame();
  auto current = world.next_frame();
  ASSERT_TRUE(previous && current);
  // The exported trajectory holds the same left-camera pose.
  const hal::StampedPose exported = world.left_camera_trajectory()[current->truth.index];
  EXPECT_EQ(exported.t_ns, current->truth.true_ns);
  EXPECT_DOUBLE_EQ(exported.pose.translation[0], current->truth.world_from_left.translation().x());
  EXPECT_DOUBLE_EQ(exported.pose.rotation[5], current->truth.world_from_left.linear()(1, 2));
  std::vector<double> static_errors, moving_errors;
  int moving_wrong_flow = 0, moving_pixels = 0;
  for (int v = 2; v < k.height - 2; v += 2) {
    for (int u = 2; u < k.width - 2; u += 2) {
      auto motion = pixel_motion(previous->truth, current->truth, k, Eigen::Vector2d(u, v));
      ASSERT_TRUE(motion) << motion.error().message;
      if (!std::isfinite(motion->depth_m) || !motion->true_in_front) continue;
      if (motion->object_id == 0) {
        EXPECT_EQ(motion->true_position, motion->ego_position);
      } else {
        ++moving_pixels;
        if ((motion->true_position - motion->ego_position).norm() > 2.0) ++moving_wrong_flow;
      }
      const Eigen::Vector2d p = motion->true_position;
      const int pu = static_cast<int>(std::lround(p.x()));
      const int pv = static_cast<int>(std::lround(p.y()));
      if (pu < 0 || pv < 0 || pu >= k.width || pv >= k.height) continue;
      if (current->truth.object_id.at<std::uint8_t>(pv, pu) != motion->object_id) continue;  // occluded
      // The point's depth in the current camera, from the motion model.
      const Eigen::Vector3d ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      Eigen::Vector3d world_point =
          previous->truth.world_from_left * (static_cast<double>(motion->depth_m) * ray);
      if (motion->object_id > 0) {
        const std::size_t d = motion->object_id - 1u;
        world_point = current->truth.disturbers[d].world_from_object *
                      (previous->truth.disturbers[d].world_from_object.inverse() * world_point);
      }
      const double predicted_z = (current->truth.world_from_left.inverse() * world_point).z();
      const double seen_z = static_cast<double>(current->truth.depth_m.at<float>(pv, pu));
      if (!std::isfinite(seen_z)) continue;  // moved onto the sky: occluded nothing, nothing to compare
      (motion->object_id == 0 ? static_errors : moving_errors)
          .push_back(std::abs(seen_z - predicted_z) / seen_z);
    }
  }
  ASSERT_GT(static_errors.size(), 500u);
  ASSERT_GT(moving_errors.size(), 100u);
  std::sort(static_errors.begin(), static_errors.end());
  std::sort(moving_errors.begin(), moving_errors.end());
  EXPECT_LT(static_errors[static_errors.size() / 2], 0.01);
  EXPECT_LT(moving_errors[moving_errors.size() / 2], 0.02);
  EXPECT_GT(moving_wrong_flow, moving_pixels / 3)
      << "disturbers should mostly move against the ego-motion flow";
}

TEST(SimFlowTruth, RejectsPixelsOutsideTheImage) {
  auto world = SimWorld::create(testing::small_config(24));
  ASSERT_TRUE(world);
  auto a = (*world)->next_frame();
  auto b = (*world)->next_frame();
  ASSERT_TRUE(a && b);
  auto motion = pixel_motion(a->truth, b->truth, (*world)->calibration().left, Eigen::Vector2d(-3, 10));
  ASSERT_FALSE(motion);
  EXPECT_EQ(motion.error().code, hal::ErrorCode::kInvalidData);
}

}  // namespace
}  // namespace ravon::mocks::sim
