// Conversions between ravon's values and the ROS 2 message layouts, without DDS.
#include <gtest/gtest.h>

#include <cmath>

#include "drivers/dds/odometry_conversion.hpp"
#include "drivers/dds/odometry_publisher.hpp"
#include "drivers/dds/quaternion.hpp"
#include "drivers/dds/ros_time.hpp"
#include "drivers/dds/status_conversion.hpp"
#include "drivers/dds/topic_names.hpp"
#include "drivers/dds/vo_pose_conversion.hpp"

namespace ravon::drivers::dds {
namespace {

hal::OdometrySample planar_sample() {
  hal::OdometrySample s;
  s.stamps.system = hal::SystemTime{1'700'000'000'123'456'789};
  s.stamps.host_arrival = hal::HostTime{1'700'000'000'200'000'000};
  s.pose = {3.5, -1.25, 2.0};
  s.covariance = {0.04, 0.01, 0.002, 0.01, 0.09, 0.003, 0.002, 0.003, 0.0025};
  return s;
}

TEST(RosCovariance, PlanarEntriesGoToRowsAndColumnsXYAndRotZ) {
  const std::array<double, 9> planar{1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::array<double, 36> ros = ros_covariance_from_planar(planar);
  // Row-major 6x6 over (x, y, z, rot x, rot y, rot z).
  EXPECT_EQ(ros[0 * 6 + 0], 1);
  EXPECT_EQ(ros[0 * 6 + 1], 2);
  EXPECT_EQ(ros[0 * 6 + 5], 3);
  EXPECT_EQ(ros[1 * 6 + 0], 4);
  EXPECT_EQ(ros[1 * 6 + 1], 5);
  EXPECT_EQ(ros[1 * 6 + 5], 6);
  EXPECT_EQ(ros[5 * 6 + 0], 7);
  EXPECT_EQ(ros[5 * 6 + 1], 8);
  EXPECT_EQ(ros[5 * 6 + 5], 9);
  for (const std::size_t k : {2u, 3u, 4u}) {
    EXPECT_EQ(ros[k * 6 + k], kUnobservedVariance) << "diagonal " << k;
    for (std::size_t j = 0; j < 6; ++j) {
      if (j != k) {
        EXPECT_EQ(ros[k * 6 + j], 0) << k << "," << j;
        EXPECT_EQ(ros[j * 6 + k], 0) << j << "," << k;
      }
    }
  }
  double ros_array[36];
  for (std::size_t i = 0; i < 36; ++i) ros_array[i] = ros[i];
  EXPECT_EQ(planar_covariance_from_ros(ros_array), planar);
}

TEST(Quaternion, FromYawIsARotationAboutZ) {
  for (const double yaw : {0.0, 0.3, -1.2, M_PI / 2, 3.0, -3.1}) {
    const Quaternion q = quaternion_from_yaw(yaw);
    EXPECT_EQ(q.x, 0);
    EXPECT_EQ(q.y, 0);
    EXPECT_NEAR(q.z * q.z + q.w * q.w, 1, 1e-15);
    EXPECT_NEAR(yaw_from_quaternion(q), yaw, 1e-12);
    // The rotation matrix of the quaternion turns x onto (cos yaw, sin yaw).
    const auto r = rotation_from_quaternion(q);
    EXPECT_NEAR(r[0], std::cos(yaw), 1e-12);
    EXPECT_NEAR(r[3], std::sin(yaw), 1e-12);
    EXPECT_NEAR(r[8], 1, 1e-12);
  }
  const Quaternion quarter = quaternion_from_yaw(M_PI / 2);
  EXPECT_NEAR(quarter.z, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(quarter.w, std::sqrt(0.5), 1e-15);
}

TEST(Quaternion, RotationRoundTripsThroughEveryBranch) {
  // Rotations whose largest quaternion component is w, x, y and z in turn.
  const Quaternion cases[] = {
      {0.1, 0.2, 0.3, 0.9}, {0.9, 0.1, -0.3, 0.2}, {-0.2, 0.9, 0.3, 0.1}, {0.3, 0.1, 0.9, -0.2}};
  for (const Quaternion& raw : cases) {
    const auto r = rotation_from_quaternion(raw);
    const Quaternion q = quaternion_from_rotation(r);
    const auto back = rotation_from_quaternion(q);
    for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(back[i], r[i], 1e-12) << i;
    EXPECT_GE(q.w, 0);
    EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1, 1e-12);
  }
}

TEST(RosTime, SplitsIntoSecondsAndNanosecondsAlsoBeforeTheEpoch) {
  const TimeMsg t = to_ros_time(hal::SystemTime{1'700'000'000'123'456'789});
  EXPECT_EQ(t.sec, 1'700'000'000);
  EXPECT_EQ(t.nanosec, 123'456'789u);
  const TimeMsg before = to_ros_time(hal::SystemTime{-1});
  EXPECT_EQ(before.sec, -1);
  EXPECT_EQ(before.nanosec, 999'999'999u);
  EXPECT_EQ(from_ros_time(before).ns, -1);
  EXPECT_EQ(from_ros_time(t).ns, 1'700'000'000'123'456'789);
}

TEST(OdometryConversion, RoundTripsAPlanarSample) {
  const hal::OdometrySample sample = planar_sample();
  const FrameIds frames;
  OdometryMsg message{};
  to_ros_odometry(sample, PlanarTwist{1.5, 0.1, -0.2, std::nullopt}, frames, message);
  EXPECT_STREQ(message.header.frame_id, "odom");
  EXPECT_STREQ(message.child_frame_id, "base_link");
  EXPECT_EQ(message.pose.pose.position.z, 0);
  EXPECT_EQ(message.twist.twist.linear.x, 1.5);
  EXPECT_EQ(message.twist.twist.angular.z, -0.2);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(message.twist.covariance[k * 6 + k], kUnobservedVariance);

  const auto back = from_ros_odometry(message, hal::HostTime{42});
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->stamps.system->ns, sample.stamps.system->ns);
  EXPECT_EQ(back->stamps.host_arrival.ns, 42);
  EXPECT_DOUBLE_EQ(back->pose.x, sample.pose.x);
  EXPECT_DOUBLE_EQ(back->pose.y, sample.pose.y);
  EXPECT_NEAR(back->pose.yaw, sample.pose.yaw, 1e-12);
  EXPECT_EQ(back->covariance, sample.covariance);
}

TEST(OdometryConversion, StampIsTheMappedTimeAndHostArrivalBeforeTheMapperIsReady) {
  hal::OdometrySample sample = planar_sample();
  EXPECT_EQ(publication_stamp(sample.stamps).ns, sample.stamps.system->ns);
  sample.stamps.system.reset();
  EXPECT_EQ(publication_stamp(sample.stamps).ns, sample.stamps.host_arrival.ns);
}

TEST(OdometryConversion, RefusesWhatAPlanarSampleCannotHold) {
  OdometryMsg good{};
  const FrameIds frames;
  to_ros_odometry(planar_sample(), {}, frames, good);

  OdometryMsg tilted = good;
  tilted.pose.pose.orientation = {0.2, 0, 0, std::sqrt(1 - 0.04)};
  const auto t = from_ros_odometry(tilted, {});
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_NE(t.error().message.find("not a rotation about z"), std::string::npos) << t.error().message;

  OdometryMsg not_unit = good;
  not_unit.pose.pose.orientation = {0, 0, 0, 2};
  EXPECT_NE(from_ros_odometry(not_unit, {}).error().message.find("unit quaternion"), std::string::npos);

  OdometryMsg nan = good;
  nan.pose.pose.position.x = std::nan("");
  EXPECT_NE(from_ros_odometry(nan, {}).error().message.find("not finite"), std::string::npos);

  OdometryMsg negative = good;
  negative.pose.covariance[5 * 6 + 5] = -1;
  EXPECT_NE(from_ros_odometry(negative, {}).error().message.find("negative variance at row 5"),
            std::string::npos);

  OdometryMsg bad_stamp = good;
  bad_stamp.header.stamp.nanosec = 1'000'000'000u;
  EXPECT_FALSE(from_ros_odometry(bad_stamp, {}));
}

TEST(FiniteDifferenceTwist, IsTheVelocityInTheFrameOfTheSampleBefore) {
  hal::OdometrySample before;
  before.stamps.system = hal::SystemTime{0};
  before.pose = {1, 1, M_PI / 2};  // facing +y
  hal::OdometrySample after = before;
  after.stamps.system = hal::SystemTime{500'000'000};
  after.pose = {1, 2, M_PI / 2 + 0.1};  // 1 m along +y in 0.5 s: forward
  const PlanarTwist twist = finite_difference_twist(before, after);
  EXPECT_NEAR(twist.forward_mps, 2, 1e-12);
  EXPECT_NEAR(twist.left_mps, 0, 1e-12);
  EXPECT_NEAR(twist.yaw_rate_rps, 0.2, 1e-12);
  // Across +-pi the yaw rate is the short way round.
  before.pose.yaw = M_PI - 0.05;
  after.pose.yaw = -M_PI + 0.05;
  EXPECT_NEAR(finite_difference_twist(before, after).yaw_rate_rps, 0.2, 1e-12);
  // No time between them: no velocity rather than infinity.
  after.stamps.system = before.stamps.system;
  EXPECT_EQ(finite_difference_twist(before, after).forward_mps, 0);
}

// Facing +y, 1 m forward in 0.5 s. The kinematics grew the covariance by the step's (forward 1e-4,
// left 4e-4, yaw 1e-5; drivers/can's WheelOdometry) on top of carrying the one before over the metre.
TEST(FiniteDifferenceTwist, ItsCovarianceIsTheStepsOverTheIntervalSquared) {
  hal::OdometrySample before;
  before.stamps.system = hal::SystemTime{0};
  before.pose = {1, 1, M_PI / 2};
  before.covariance = {0.01, 0, 0, 0, 0.02, 0, 0, 0, 0.001};
  hal::OdometrySample after = before;
  after.stamps.system = hal::SystemTime{500'000'000};
  after.pose = {1, 2, M_PI / 2};
  // F before F^T with F's yaw column (-1, 0, 1), plus the step rotated into odom (forward along +y).
  after.covariance = {0.011 + 4e-4, 0, -0.001, 0, 0.02 + 1e-4, 0, -0.001, 0, 0.001 + 1e-5};
  const PlanarTwist twist = finite_difference_twist(before, after);
  ASSERT_TRUE(twist.covariance);
  const std::array<double, 9> expected{1e-4 / 0.25, 0, 0, 0, 4e-4 / 0.25, 0, 0, 0, 1e-5 / 0.25};
  for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR((*twist.covariance)[i], expected[i], 1e-12) << i;

  OdometryMsg message{};
  const FrameIds frames;
  to_ros_odometry(after, twist, frames, message);
  EXPECT_NEAR(message.twist.covariance[0], 4e-4, 1e-12) << "forward";
  EXPECT_NEAR(message.twist.covariance[7], 1.6e-3, 1e-12) << "left";
  EXPECT_NEAR(message.twist.covariance[35], 4e-5, 1e-12) << "yaw rate";
  for (const std::size_t k : {2, 3, 4}) EXPECT_EQ(message.twist.covariance[k * 6 + k], kUnobservedVariance);
}

TEST(FiniteDifferenceTwist, ItsCovarianceIsFlooredWhereThePoseCovarianceDidNotGrow) {
  hal::OdometrySample before;
  before.stamps.system = hal::SystemTime{0};
  before.covariance = {0.01, 0.002, 0, 0.002, 0.01, 0, 0, 0, 0.001};
  hal::OdometrySample after = before;
  after.stamps.system = hal::SystemTime{10'000'000};
  after.covariance = {0.005, 0.009, 0, 0.009, 0.02, 0, 0, 0, 0.001};  // shrank (a restart), and a standstill
  const PlanarTwist twist = finite_difference_twist(before, after);
  ASSERT_TRUE(twist.covariance);
  const auto& c = *twist.covariance;
  EXPECT_EQ(c[0], kMinTwistVariance);
  EXPECT_NEAR(c[4], 0.01 / 1e-4, 1e-9);
  EXPECT_EQ(c[8], kMinTwistVariance);
  EXPECT_EQ(c[1], c[3]);
  EXPECT_LE(std::abs(c[1]), std::sqrt(c[0] * c[4])) << "a correlation beyond 1";
  after.stamps.system = before.stamps.system;
  EXPECT_FALSE(finite_difference_twist(before, after).covariance) << "no interval, no covariance";
}

// The kinematics' propagation leaves the covariance asymmetric at rounding level, and the first pose has
// none: a ROS 2 reader gets it symmetric, with positive variances.
TEST(OdometryConversion, ThePoseCovarianceGoesOutSymmetricWithPositiveVariances) {
  hal::OdometrySample sample;
  sample.stamps.system = hal::SystemTime{1};
  sample.covariance = {0.04, 0.01 + 1e-17, 0.002, 0.01, 0.09, 0.003, 0.002 - 1e-17, 0.003, 0.0025};
  OdometryMsg message{};
  const FrameIds frames;
  to_ros_odometry(sample, {}, frames, message);
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t j = 0; j < 6; ++j)
      EXPECT_EQ(message.pose.covariance[i * 6 + j], message.pose.covariance[j * 6 + i]);
  }
  EXPECT_NEAR(message.pose.covariance[1], 0.01, 1e-16);

  sample.covariance = {};
  to_ros_odometry(sample, {}, frames, message);
  for (const std::size_t k : {0, 7, 35}) EXPECT_EQ(message.pose.covariance[k], kMinPoseVariance) << k;
}

TEST(VoPoseConversion, RoundTripsAFullPoseThroughBothMessages) {
  VoPose pose;
  pose.stamp = hal::SystemTime{123'000'000'001};
  pose.world_from_body.rotation = rotation_from_quaternion({0.1, -0.2, 0.3, 0.9});
  pose.world_from_body.translation = {1, -2, 0.5};
  for (std::size_t i = 0; i < 36; ++i) pose.covariance[i] = static_cast<double>(i) * 0.01;
  const FrameIds frames{"vo_world", "camera"};

  OdometryMsg odometry{};
  to_ros_odometry(pose, frames, odometry);
  for (std::size_t i = 0; i < 36; ++i)
    EXPECT_EQ(odometry.twist.covariance[i], i % 7 == 0 ? kUnobservedVariance : 0) << "no twist: " << i;
  PoseWithCovarianceStampedMsg stamped{};
  const std::string frame = "vo_world";
  to_ros_pose_stamped(pose, frame, stamped);
  EXPECT_STREQ(stamped.header.frame_id, "vo_world");

  for (const auto& back : {vo_pose_from_ros(odometry), vo_pose_from_ros(stamped)}) {
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->stamp.ns, pose.stamp.ns);
    EXPECT_EQ(back->world_from_body.translation, pose.world_from_body.translation);
    for (std::size_t i = 0; i < 9; ++i)
      EXPECT_NEAR(back->world_from_body.rotation[i], pose.world_from_body.rotation[i], 1e-12);
    EXPECT_EQ(back->covariance, pose.covariance);
  }
}

TEST(VoPoseConversion, CarriesTheTwistAndGivesTheTransform) {
  VoPose pose;
  pose.stamp = hal::SystemTime{5'250'000'000};
  pose.world_from_body.rotation = rotation_from_quaternion({0, 0, 0.6, 0.8});
  pose.world_from_body.translation = {3, 4, 0.25};
  pose.twist.emplace();
  pose.twist->linear = {1.25, -0.5, 0.1};
  pose.twist->angular = {0.01, 0.02, 0.3};
  for (std::size_t i = 0; i < 36; ++i) pose.twist->covariance[i] = static_cast<double>(i) + 1;
  const FrameIds frames{"odom", "base_link"};

  OdometryMsg odometry{};
  to_ros_odometry(pose, frames, odometry);
  EXPECT_EQ(odometry.twist.twist.linear.y, -0.5);
  EXPECT_EQ(odometry.twist.twist.angular.z, 0.3);
  for (std::size_t i = 0; i < 36; ++i) EXPECT_EQ(odometry.twist.covariance[i], static_cast<double>(i) + 1);

  TransformStampedMsg transform{};
  to_ros_transform(pose, frames, transform);
  EXPECT_STREQ(transform.header.frame_id, "odom");
  EXPECT_STREQ(transform.child_frame_id, "base_link");
  EXPECT_EQ(transform.header.stamp.sec, 5);
  EXPECT_EQ(transform.header.stamp.nanosec, 250'000'000u);
  EXPECT_EQ(transform.transform.translation.x, 3);
  EXPECT_EQ(transform.transform.translation.z, 0.25);
  EXPECT_NEAR(transform.transform.rotation.z, 0.6, 1e-12);
  EXPECT_NEAR(transform.transform.rotation.w, 0.8, 1e-12);
  EXPECT_EQ(transform.transform.rotation.z, odometry.pose.pose.orientation.z) << "the same pose on both";
}

TEST(StatusConversion, VoStatusComputesTheShareAndRefusesUnknownHealth) {
  const VoStatus status{hal::SystemTime{5}, 200, 50, 120, VoHealth::kDegraded};
  const std::string frame = "camera";
  VoStatusMsg message{};
  to_ros_vo_status(status, frame, message);
  EXPECT_FLOAT_EQ(message.wrong_flow_share, 0.25f);
  EXPECT_EQ(message.health, ravon_msgs_msg_dds__VoStatus_Constants_HEALTH_DEGRADED);
  const auto back = vo_status_from_ros(message);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->inliers, 120u);
  EXPECT_EQ(back->health, VoHealth::kDegraded);

  VoStatus flagged = status;
  flagged.vision_only = true;
  flagged.camera_lost = true;
  flagged.receive_to_pose_ns = 7'500'000;
  to_ros_vo_status(flagged, frame, message);
  const auto flags = vo_status_from_ros(message);
  ASSERT_TRUE(flags);
  EXPECT_TRUE(flags->vision_only);
  EXPECT_FALSE(flags->prior_distrusted);
  EXPECT_TRUE(flags->camera_lost);
  EXPECT_EQ(flags->receive_to_pose_ns, 7'500'000);
  message.receive_to_pose_ns = -1;
  EXPECT_FALSE(vo_status_from_ros(message)) << "a negative latency";
  message.receive_to_pose_ns = 0;

  message.health = 9;
  EXPECT_NE(vo_status_from_ros(message).error().message.find("health 9"), std::string::npos);
  message.health = 0;
  message.inliers = 201;
  EXPECT_FALSE(vo_status_from_ros(message));

  const VoStatus empty{hal::SystemTime{5}, 0, 0, 0, VoHealth::kLost};
  to_ros_vo_status(empty, frame, message);
  EXPECT_EQ(message.wrong_flow_share, 0.0f);
}

TEST(StatusConversion, TimeHealthRoundTripsAndNeedsAClockName) {
  const TimeHealth health{hal::SystemTime{77}, "dsp", true, 1500, 2, 1000, 3, 1, 0};
  TimeHealthMsg message{};
  to_ros_time_health(health, message);
  const auto back = time_health_from_ros(message);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->clock, "dsp");
  EXPECT_EQ(back->error_bound_ns, 1500);
  EXPECT_EQ(back->resets, 1u);
  message.clock = const_cast<char*>("");
  EXPECT_NE(time_health_from_ros(message).error().message.find("clock is empty"), std::string::npos);
}

TEST(TopicNames, MapRos2NamesOntoDdsNames) {
  EXPECT_EQ(dds_topic_name("/vo/odom").value(), "rt/vo/odom");
  EXPECT_EQ(dds_topic_name(kWheelOdometryTopic).value(), "rt/odom");
  for (const char* bad : {"odom", "", "/", "/vo//odom", "/vo/odom/", "/1odom", "/vo/od-om"}) {
    const auto name = dds_topic_name(bad);
    ASSERT_FALSE(name) << bad;
    EXPECT_EQ(name.error().code, hal::ErrorCode::kConfig);
    EXPECT_NE(name.error().message.find(bad), std::string::npos);
  }
}

}  // namespace
}  // namespace ravon::drivers::dds
