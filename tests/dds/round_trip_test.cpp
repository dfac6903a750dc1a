// Every message type through a real Cyclone DDS participant on loopback, writer and reader in-process.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "drivers/dds/odometry_publisher.hpp"
#include "drivers/dds/odometry_subscriber.hpp"
#include "drivers/dds/quaternion.hpp"
#include "drivers/dds/status_conversion.hpp"
#include "drivers/dds/vo_pose_conversion.hpp"
#include "drivers/dds/vo_publisher.hpp"
#include "loopback.hpp"
#include "odometry_collector.hpp"

namespace ravon::drivers::dds {
namespace {

using namespace std::chrono_literals;
using dds_testing::private_topic;

class RoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    dds_testing::use_loopback_config();
    auto created = Participant::create();
    ASSERT_TRUE(created) << created.error().message;
    participant.emplace(std::move(*created));
  }

  template <typename Message>
  Topic<Message> topic(const std::string& ros_name) {
    auto t = Topic<Message>::create(*participant, dds_topic_name(private_topic(ros_name)).value());
    EXPECT_TRUE(t) << t.error().message;
    return std::move(*t);
  }

  // Takes from `reader` until one sample came (up to 5 s) and checks it inside the loan.
  template <typename Message, typename Check>
  void receive_one(Reader<Message>& reader, Check check) {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    std::size_t taken = 0;
    while (taken == 0 && std::chrono::steady_clock::now() < deadline) {
      auto n = reader.take([&](const Message& message, const dds_sample_info_t&) { check(message); });
      ASSERT_TRUE(n) << n.error().message;
      taken += *n;
      if (taken == 0) std::this_thread::sleep_for(1ms);
    }
    EXPECT_EQ(taken, 1u);
  }

  template <typename Message>
  std::string type_name(const Topic<Message>& t) {
    std::array<char, 256> name{};
    EXPECT_GT(dds_get_type_name(t.get(), name.data(), name.size()), 0);  // the length of the name
    return name.data();
  }

  std::optional<Participant> participant;
};

TEST_F(RoundTrip, TheTypesCarryTheDdsNamesRos2Uses) {
  EXPECT_EQ(type_name(topic<OdometryMsg>("/odom")), "nav_msgs::msg::dds_::Odometry_");
  EXPECT_EQ(type_name(topic<PoseWithCovarianceStampedMsg>("/pose")),
            "geometry_msgs::msg::dds_::PoseWithCovarianceStamped_");
  EXPECT_EQ(type_name(topic<VoStatusMsg>("/vo/status")), "ravon_msgs::msg::dds_::VoStatus_");
  EXPECT_EQ(type_name(topic<TimeHealthMsg>("/time_health")), "ravon_msgs::msg::dds_::TimeHealth_");
}

TEST_F(RoundTrip, Odometry) {
  const auto t = topic<OdometryMsg>("/odom");
  auto writer = Writer<OdometryMsg>::create(*participant, t, QosProfile::kStream).value();
  auto reader = Reader<OdometryMsg>::create(*participant, t, QosProfile::kStream).value();
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));

  hal::OdometrySample sample;
  sample.stamps.system = hal::SystemTime{1'700'000'001'000'000'005};
  sample.pose = {10.5, -3.25, -2.5};
  sample.covariance = {0.1, 0.01, 0.02, 0.01, 0.2, 0.03, 0.02, 0.03, 0.3};
  const FrameIds frames{"odom", "base_link"};
  OdometryMsg sent{};
  to_ros_odometry(sample, PlanarTwist{0.7, -0.1, 0.05, std::nullopt}, frames, sent);
  ASSERT_TRUE(writer.write(sent));

  receive_one(reader, [&](const OdometryMsg& got) {
    EXPECT_EQ(got.header.stamp.sec, sent.header.stamp.sec);
    EXPECT_EQ(got.header.stamp.nanosec, 5u);
    EXPECT_STREQ(got.header.frame_id, "odom");
    EXPECT_STREQ(got.child_frame_id, "base_link");
    EXPECT_EQ(got.pose.pose.position.x, 10.5);
    EXPECT_EQ(got.pose.pose.position.y, -3.25);
    EXPECT_EQ(got.pose.pose.orientation.z, sent.pose.pose.orientation.z);
    EXPECT_EQ(got.pose.pose.orientation.w, sent.pose.pose.orientation.w);
    for (std::size_t i = 0; i < 36; ++i) {
      EXPECT_EQ(got.pose.covariance[i], sent.pose.covariance[i]) << i;
      EXPECT_EQ(got.twist.covariance[i], sent.twist.covariance[i]) << i;
    }
    EXPECT_EQ(got.twist.twist.linear.x, 0.7);
    EXPECT_EQ(got.twist.twist.linear.y, -0.1);
    EXPECT_EQ(got.twist.twist.angular.z, 0.05);
    const auto back = from_ros_odometry(got, hal::HostTime{});
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_NEAR(back->pose.yaw, -2.5, 1e-12);
  });
}

TEST_F(RoundTrip, PoseWithCovarianceStamped) {
  const auto t = topic<PoseWithCovarianceStampedMsg>("/vo/pose");
  auto writer = Writer<PoseWithCovarianceStampedMsg>::create(*participant, t, QosProfile::kStream).value();
  auto reader = Reader<PoseWithCovarianceStampedMsg>::create(*participant, t, QosProfile::kStream).value();
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));

  VoPose pose;
  pose.stamp = hal::SystemTime{42'000'000'007};
  pose.world_from_body.rotation = rotation_from_quaternion({0.2, 0.1, -0.4, 0.8});
  pose.world_from_body.translation = {0.5, 1.5, -0.25};
  for (std::size_t i = 0; i < 36; ++i) pose.covariance[i] = 1.0 / static_cast<double>(i + 1);
  const std::string frame = "vo_world";
  PoseWithCovarianceStampedMsg sent{};
  to_ros_pose_stamped(pose, frame, sent);
  ASSERT_TRUE(writer.write(sent));

  receive_one(reader, [&](const PoseWithCovarianceStampedMsg& got) {
    EXPECT_STREQ(got.header.frame_id, "vo_world");
    const auto back = vo_pose_from_ros(got);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->stamp.ns, pose.stamp.ns);
    EXPECT_EQ(back->world_from_body.translation, pose.world_from_body.translation);
    for (std::size_t i = 0; i < 9; ++i)
      EXPECT_NEAR(back->world_from_body.rotation[i], pose.world_from_body.rotation[i], 1e-12);
    EXPECT_EQ(back->covariance, pose.covariance);
  });
}

TEST_F(RoundTrip, VoStatus) {
  const auto t = topic<VoStatusMsg>("/vo/status");
  auto writer = Writer<VoStatusMsg>::create(*participant, t, QosProfile::kStatus).value();
  auto reader = Reader<VoStatusMsg>::create(*participant, t, QosProfile::kStatus).value();
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  const std::string frame = "camera_left";
  VoStatusMsg sent{};
  to_ros_vo_status(VoStatus{hal::SystemTime{9'000'000'000}, 180, 45, 110, VoHealth::kOdometryFallback}, frame,
                   sent);
  ASSERT_TRUE(writer.write(sent));
  receive_one(reader, [&](const VoStatusMsg& got) {
    EXPECT_STREQ(got.header.frame_id, "camera_left");
    EXPECT_FLOAT_EQ(got.wrong_flow_share, 0.25f);
    const auto back = vo_status_from_ros(got);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->stamp.ns, 9'000'000'000);
    EXPECT_EQ(back->tracked, 180u);
    EXPECT_EQ(back->wrong_flow, 45u);
    EXPECT_EQ(back->inliers, 110u);
    EXPECT_EQ(back->health, VoHealth::kOdometryFallback);
  });
}

TEST_F(RoundTrip, TimeHealthReachesAReaderThatJoinsLate) {
  const auto t = topic<TimeHealthMsg>("/time_health");
  auto writer = Writer<TimeHealthMsg>::create(*participant, t, QosProfile::kStatus).value();
  const TimeHealth health{hal::SystemTime{11}, "dsp", true, 2500, 3, 4000, 12, 1, 2};
  TimeHealthMsg sent{};
  to_ros_time_health(health, sent);
  ASSERT_TRUE(writer.write(sent));  // no reader yet: transient-local keeps it for the one to come

  auto reader = Reader<TimeHealthMsg>::create(*participant, t, QosProfile::kStatus).value();
  receive_one(reader, [&](const TimeHealthMsg& got) {
    const auto back = time_health_from_ros(got);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->clock, "dsp");
    EXPECT_TRUE(back->ready);
    EXPECT_EQ(back->error_bound_ns, 2500);
    EXPECT_EQ(back->epoch, 3u);
    EXPECT_EQ(back->samples, 4000u);
    EXPECT_EQ(back->outliers, 12u);
    EXPECT_EQ(back->resets, 1u);
    EXPECT_EQ(back->clock_steps, 2u);
  });
}

TEST_F(RoundTrip, VoPublisherWritesPosesTransformsAndStatusOnTheirTopics) {
  const VoPublisherConfig config{
      private_topic("/vo/odom"), private_topic("/vo/status"), private_topic("/tf"), {"vo_odom", "base_link"}};
  auto publisher = VoPublisher::create(*participant, config);
  ASSERT_TRUE(publisher) << publisher.error().message;
  const auto pose_topic = topic<OdometryMsg>("/vo/odom");
  const auto tf_topic = topic<TfMessageMsg>("/tf");
  const auto status_topic = topic<VoStatusMsg>("/vo/status");
  auto poses = Reader<OdometryMsg>::create(*participant, pose_topic, QosProfile::kStream).value();
  auto transforms = Reader<TfMessageMsg>::create(*participant, tf_topic, QosProfile::kStream).value();
  auto statuses = Reader<VoStatusMsg>::create(*participant, status_topic, QosProfile::kStatus).value();
  ASSERT_TRUE(poses.wait_for_writers(1, 5s));
  ASSERT_TRUE(transforms.wait_for_writers(1, 5s));
  ASSERT_TRUE(statuses.wait_for_writers(1, 5s));

  VoPose pose;
  pose.stamp = hal::SystemTime{77'000'000'000};
  pose.world_from_body.translation = {4, 5, 6};
  pose.covariance[0] = 0.5;
  pose.twist.emplace();
  pose.twist->linear = {1.5, 0, 0};
  pose.twist->covariance[0] = 0.25;
  ASSERT_TRUE(publisher->publish(pose));
  VoStatus status{pose.stamp, 100, 10, 80, VoHealth::kOk};
  status.prior_distrusted = true;
  status.receive_to_pose_ns = 12'000'000;
  ASSERT_TRUE(publisher->publish(status));
  receive_one(poses, [&](const OdometryMsg& got) {
    EXPECT_STREQ(got.header.frame_id, "vo_odom");
    EXPECT_STREQ(got.child_frame_id, "base_link");
    EXPECT_EQ(got.pose.pose.position.z, 6);
    EXPECT_EQ(got.pose.covariance[0], 0.5);
    EXPECT_EQ(got.twist.twist.linear.x, 1.5);
    EXPECT_EQ(got.twist.covariance[0], 0.25);
  });
  receive_one(transforms, [&](const TfMessageMsg& got) {
    ASSERT_EQ(got.transforms._length, 1u);
    const TransformStampedMsg& t = got.transforms._buffer[0];
    EXPECT_STREQ(t.header.frame_id, "vo_odom");
    EXPECT_STREQ(t.child_frame_id, "base_link");
    EXPECT_EQ(t.header.stamp.sec, 77);
    EXPECT_EQ(t.transform.translation.y, 5);
    EXPECT_EQ(t.transform.rotation.w, 1);
  });
  receive_one(statuses, [&](const VoStatusMsg& got) {
    EXPECT_EQ(got.inliers, 80u);
    EXPECT_FLOAT_EQ(got.wrong_flow_share, 0.1f);
    EXPECT_TRUE(got.prior_distrusted);
    EXPECT_FALSE(got.vision_only);
    EXPECT_EQ(got.receive_to_pose_ns, 12'000'000);
  });
}

hal::OdometrySample line_sample(std::uint32_t k) {
  hal::OdometrySample s;
  s.stamps.system = hal::SystemTime{1'000'000'000 + static_cast<std::int64_t>(k) * 10'000'000};
  s.pose = {0.01 * k, 0, 0};
  s.covariance = {1e-4 * (k + 1), 0, 0, 0, 1e-5 * (k + 1), 0, 0, 0,
                  1e-5 * (k + 1)};  // above kMinPoseVariance
  return s;
}

TEST_F(RoundTrip, SubscriberDeliversInOrderAndFlagsSilenceAndANewWriter) {
  OdometrySubscriberConfig config;
  config.topic = private_topic("/odom");
  // Limits far above what a loaded 2-core machine stalls for, so that only the real silence is flagged.
  config.gaps = StreamGapConfig{500'000'000, 1'000'000'000};
  dds_testing::OdometryCollector collected;
  auto subscriber = OdometrySubscriber::create(*participant, config, collected.handlers());
  ASSERT_TRUE(subscriber) << subscriber.error().message;

  const OdometryPublisherConfig publisher_config{config.topic, {}};
  {
    auto publisher = OdometryPublisher::create(*participant, publisher_config).value();
    ASSERT_TRUE(publisher.wait_for_subscribers(1, 5s));
    for (std::uint32_t k = 0; k < 50; ++k) {
      ASSERT_TRUE(publisher.publish(line_sample(k)));
      std::this_thread::sleep_for(2ms);
    }
    ASSERT_TRUE(collected.wait_for([](const auto& s, const auto&) { return s.size() == 50; }, 5s))
        << collected.sample_count() << " of 50";
    ASSERT_TRUE(collected.wait_for([](const auto&, const auto& g) { return g.size() == 1; }, 5s))
        << "the silence after the last sample was not flagged";
  }
  const auto samples = collected.samples();
  for (std::uint32_t k = 0; k < 50; ++k) {
    EXPECT_EQ(samples[k].sample.stamps.system->ns, line_sample(k).stamps.system->ns) << k;
    EXPECT_EQ(samples[k].sample.pose.x, line_sample(k).pose.x) << k;
    EXPECT_EQ(samples[k].sample.covariance, line_sample(k).covariance) << k;
    EXPECT_EQ(samples[k].sample.sequence, k);
    EXPECT_NEAR(samples[k].sample.distance_m, 0.01 * k, 1e-12);
  }
  const auto silence = collected.gaps().at(0);
  EXPECT_EQ(silence.cause, GapCause::kSilence);
  EXPECT_TRUE(silence.open);
  EXPECT_EQ(silence.last_before.ns, line_sample(49).stamps.system->ns);

  // Another writer (as after a restart of the odometry node) whose pose starts again at the identity.
  auto restarted = OdometryPublisher::create(*participant, publisher_config).value();
  ASSERT_TRUE(restarted.wait_for_subscribers(1, 5s));
  hal::OdometrySample first = line_sample(0);
  first.stamps.system = hal::SystemTime{line_sample(49).stamps.system->ns + 2'000'000'000};
  ASSERT_TRUE(restarted.publish(first));
  ASSERT_TRUE(
      collected.wait_for([](const auto& s, const auto& g) { return s.size() == 51 && g.size() == 2; }, 5s));
  const auto resumed = collected.gaps().at(1);
  EXPECT_EQ(resumed.cause, GapCause::kWriterChanged);
  EXPECT_FALSE(resumed.open);
  EXPECT_EQ(resumed.last_before.ns, line_sample(49).stamps.system->ns);
  EXPECT_EQ(resumed.first_after->ns, first.stamps.system->ns);
  EXPECT_EQ(collected.samples().back().sample.distance_m, 0) << "the distance restarts with the new stream";
  EXPECT_TRUE(collected.errors().empty());
  EXPECT_EQ((*subscriber)->statistics().received, 51u);
}

// line_sample's covariance grows by (1e-4, ~1e-5, 1e-5) every 10 ms.
TEST_F(RoundTrip, OdometryPublisherFillsTheTwistCovariance) {
  const auto t = topic<OdometryMsg>("/odom_twist");
  auto reader = Reader<OdometryMsg>::create(*participant, t, QosProfile::kStream).value();
  auto publisher = OdometryPublisher::create(*participant, {private_topic("/odom_twist"), {}}).value();
  ASSERT_TRUE(publisher.wait_for_subscribers(1, 5s));
  for (std::uint32_t k = 1; k <= 2; ++k) ASSERT_TRUE(publisher.publish(line_sample(k)));
  std::vector<std::array<double, 36>> received;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (received.size() < 2 && std::chrono::steady_clock::now() < deadline) {
    ASSERT_TRUE(reader.take([&](const OdometryMsg& got, const dds_sample_info_t&) {
      std::array<double, 36> c{};
      std::copy(std::begin(got.twist.covariance), std::end(got.twist.covariance), c.begin());
      received.push_back(c);
    }));
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_EQ(received.size(), 2u);
  EXPECT_EQ(received[0][0], kUnobservedVariance) << "no velocity is known from the first sample";
  EXPECT_NEAR(received[1][0], 1.0, 1e-9) << "forward: 1e-4 m^2 over (10 ms)^2";
  EXPECT_NEAR(received[1][35], 0.1, 1e-9) << "yaw rate";
  EXPECT_EQ(received[1][14], kUnobservedVariance);
}

TEST_F(RoundTrip, SubscriberRefusesAnInvalidMessageAndSaysWhy) {
  OdometrySubscriberConfig config;
  config.topic = private_topic("/odom_bad");
  dds_testing::OdometryCollector collected;
  auto subscriber = OdometrySubscriber::create(*participant, config, collected.handlers()).value();
  const auto t = topic<OdometryMsg>("/odom_bad");
  auto writer = Writer<OdometryMsg>::create(*participant, t, QosProfile::kStream).value();
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  const FrameIds frames;
  OdometryMsg message{};
  to_ros_odometry(line_sample(1), {}, frames, message);
  message.pose.pose.orientation = {0, 0, 0, 0};
  ASSERT_TRUE(writer.write(message));
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (collected.errors().empty() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(1ms);
  ASSERT_EQ(collected.errors().size(), 1u);
  EXPECT_NE(collected.errors()[0].message.find("unit quaternion"), std::string::npos);
  EXPECT_EQ(subscriber->statistics().refused, 1u);
  EXPECT_EQ(collected.sample_count(), 0u);
}

TEST_F(RoundTrip, SubscriberRefusesAnUnusableConfiguration) {
  dds_testing::OdometryCollector collected;
  OdometrySubscriberConfig config;
  config.topic = "odom";
  EXPECT_EQ(OdometrySubscriber::create(*participant, config, collected.handlers()).error().code,
            hal::ErrorCode::kConfig);
  config.topic = "/odom";
  config.gaps.silence_limit_ns = 0;
  EXPECT_FALSE(OdometrySubscriber::create(*participant, config, collected.handlers()));
  config.gaps = {};
  EXPECT_FALSE(OdometrySubscriber::create(*participant, config, OdometryHandlers{}));
}

}  // namespace
}  // namespace ravon::drivers::dds
