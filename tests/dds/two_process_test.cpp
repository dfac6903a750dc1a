// ravon-odom-node in a child process publishes over loopback; this process subscribes. Measures the
// publish-to-receive and publish-to-history latency (printed, not asserted), then kills the node, sees the
// gap flagged, restarts it and receives again.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "drivers/dds/odometry_subscriber.hpp"
#include "drivers/dds/status_conversion.hpp"
#include "foreign_reader.hpp"
#include "loopback.hpp"
#include "odometry_collector.hpp"
#include "timesync/odometry_history.hpp"

namespace ravon::drivers::dds {
namespace {

using namespace std::chrono_literals;
using dds_testing::ChildProcess;
using dds_testing::OdometryCollector;
using dds_testing::ReceivedOdometry;

constexpr double kSpeed = 1.0;
constexpr double kYawRate = 0.5;
constexpr std::size_t kSamples = 300;  // 3 s at 100 Hz
constexpr StreamGapConfig kTolerantGaps{1'000'000'000, 500'000'000};

std::vector<std::string> node_command(const std::string& topic) {
  return {RAVON_ODOM_NODE,
          "--topic",
          topic,
          "--rate",
          "100",
          "--drive",
          "circle",
          "--speed",
          std::to_string(kSpeed),
          "--yaw-rate",
          std::to_string(kYawRate)};
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(std::lround(p * static_cast<double>(values.size() - 1)));
  return values[index];
}

void expect_a_stream_on_the_circle(const std::vector<ReceivedOdometry>& received) {
  const double radius = kSpeed / kYawRate;
  for (std::size_t i = 0; i < received.size(); ++i) {
    const auto& s = received[i].sample;
    // The node drives a circle about (0, radius) from the origin.
    EXPECT_NEAR(std::hypot(s.pose.x, s.pose.y - radius), radius, 1e-9) << i;
    EXPECT_GE(s.covariance[0], 0) << i;
    if (i > 0) {
      const auto& before = received[i - 1].sample;
      EXPECT_GT(s.stamps.system->ns, before.stamps.system->ns) << "out of order at " << i;
      EXPECT_GE(s.covariance[8], before.covariance[8]) << "yaw variance shrank at " << i;
    }
  }
}

// The node's odometry reaches both readers a ROS 2 node makes (issue 21: a reliable one got
// REQUESTED_INCOMPATIBLE_QOS from the best-effort writer and nothing else), with the twist's covariance.
TEST(TwoProcesses, BothRos2ReadersReceiveTheNodesOdometry) {
  dds_testing::use_loopback_config();
  auto participant = Participant::create();
  ASSERT_TRUE(participant) << participant.error().message;
  const std::string topic = dds_testing::private_topic("/odom_ros2");
  using dds_testing::ForeignReader;
  using dds_testing::Ros2Reader;
  ForeignReader<OdometryMsg> reliable(*participant, topic, Ros2Reader::kDefault);
  ForeignReader<OdometryMsg> sensor(*participant, topic, Ros2Reader::kSensorData);
  ChildProcess node(node_command(topic));
  ASSERT_TRUE(node.running());
  const double radius = kSpeed / kYawRate;
  std::size_t from_reliable = 0, from_sensor = 0;
  const auto check = [&](const OdometryMsg& got) {
    EXPECT_NEAR(std::hypot(got.pose.pose.position.x, got.pose.pose.position.y - radius), radius, 1e-9);
    EXPECT_GT(got.twist.covariance[0], 0) << "the twist's covariance is filled";
    EXPECT_GT(got.twist.covariance[35], 0);
  };
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while ((from_reliable < 50 || from_sensor < 50) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(10ms);
    from_reliable += reliable.take(check);
    from_sensor += sensor.take(check);
  }
  EXPECT_GE(from_reliable, 50u) << "the ROS 2 default reader";
  EXPECT_GE(from_sensor, 50u) << "the SensorDataQoS reader";
  EXPECT_EQ(reliable.incompatible_qos(), 0u);
  EXPECT_EQ(sensor.incompatible_qos(), 0u);
}

TEST(TwoProcesses, OdometryFromAnotherProcessSurvivesARestartOfTheNode) {
  dds_testing::use_loopback_config();
  auto participant = Participant::create();
  ASSERT_TRUE(participant) << participant.error().message;
  OdometrySubscriberConfig config;
  config.topic = dds_testing::private_topic("/odom");
  // Limits far above what a loaded 2-core machine stalls for, so that only the kill is flagged.
  config.gaps = kTolerantGaps;
  // The application's side: every received sample goes into the odometry history the VO looks up.
  auto history = timesync::OdometryHistory::create({});
  ASSERT_TRUE(history) << history.error().message;
  OdometryCollector collected(**history);
  auto subscriber = OdometrySubscriber::create(*participant, config, collected.handlers());
  ASSERT_TRUE(subscriber) << subscriber.error().message;

  auto node = std::make_unique<ChildProcess>(node_command(config.topic));
  ASSERT_TRUE(node->running());
  ASSERT_TRUE(collected.wait_for([](const auto& s, const auto&) { return s.size() >= kSamples; }, 30s))
      << "received " << collected.sample_count() << " of " << kSamples;
  const auto first_run = collected.samples();
  expect_a_stream_on_the_circle(first_run);
  EXPECT_TRUE(collected.gaps().empty())
      << "a gap in a steady stream: " << to_string(collected.gaps()[0].cause);

  // From dds_write in the node (the DDS source timestamp) to the subscriber's hand-over, and to the
  // sample being in the history.
  std::vector<double> to_receive_ms;
  std::vector<double> to_history_ms;
  for (const auto& r : first_run) {
    ASSERT_TRUE(r.pushed) << r.pushed.error().message;
    to_receive_ms.push_back(static_cast<double>(r.reception.received.ns - r.reception.written.ns) * 1e-6);
    to_history_ms.push_back(static_cast<double>(r.in_history.ns - r.reception.written.ns) * 1e-6);
  }
  for (const auto& [name, values] :
       {std::pair{"publish-to-receive", &to_receive_ms}, std::pair{"publish-to-history", &to_history_ms}}) {
    std::printf("%s latency over %zu samples: p50 %.3f ms, p99 %.3f ms, max %.3f ms\n", name, values->size(),
                percentile(*values, 0.5), percentile(*values, 0.99), percentile(*values, 1.0));
  }
  RecordProperty("history_latency_p50_ms", std::to_string(percentile(to_history_ms, 0.5)));
  RecordProperty("history_latency_p99_ms", std::to_string(percentile(to_history_ms, 0.99)));

  // The history answers between two received samples.
  const auto& a = first_run[kSamples / 2].sample;
  const auto& b = first_run[kSamples / 2 + 1].sample;
  const timesync::Lookup between =
      (*history)->lookup(hal::SystemTime{(a.stamps.system->ns + b.stamps.system->ns) / 2});
  ASSERT_EQ(between.status, timesync::LookupStatus::kPose) << to_string(between.status);
  EXPECT_NEAR(between.sample.pose.x, (a.pose.x + b.pose.x) / 2, 1e-3);

  // A crash: no goodbye from the writer, only silence.
  node->kill_hard();
  ASSERT_TRUE(collected.wait_for([](const auto&, const auto& g) { return !g.empty(); }, 10s))
      << "the silence after the kill was not flagged";
  const StreamGap silence = collected.gaps().at(0);
  EXPECT_EQ(silence.cause, GapCause::kSilence);
  EXPECT_TRUE(silence.open);
  // Once the silence is flagged, everything the killed node sent has been handed over.
  const auto until_kill = collected.samples();
  const std::size_t before_kill = until_kill.size();
  const auto last_before = until_kill[before_kill - 1].sample.stamps.system.value().ns;
  EXPECT_EQ(silence.last_before.ns, last_before);

  node = std::make_unique<ChildProcess>(node_command(config.topic));
  ASSERT_TRUE(collected.wait_for(
      [&](const auto& s, const auto& g) { return s.size() >= before_kill + 100 && g.size() >= 2; }, 30s))
      << "after the restart: " << collected.sample_count() - before_kill << " samples, "
      << collected.gaps().size() << " gaps";
  const StreamGap resumed = collected.gaps().at(1);
  EXPECT_EQ(resumed.cause, GapCause::kWriterChanged);
  EXPECT_FALSE(resumed.open);
  EXPECT_EQ(resumed.last_before.ns, last_before);
  ASSERT_TRUE(resumed.first_after);
  EXPECT_GT(resumed.first_after->ns, last_before);
  const auto all = collected.samples();
  const std::vector<ReceivedOdometry> second_run(all.begin() + static_cast<std::ptrdiff_t>(before_kill),
                                                 all.end());
  expect_a_stream_on_the_circle(second_run);
  EXPECT_EQ(second_run.front().sample.distance_m, 0) << "the restarted node's stream starts anew";
  EXPECT_EQ(collected.gaps().size(), 2u);
  EXPECT_TRUE(collected.errors().empty());
  for (const auto& r : second_run) EXPECT_TRUE(r.pushed) << r.pushed.error().message;
  // No pose is made up across the gap.
  const timesync::Lookup in_gap =
      (*history)->lookup(hal::SystemTime{(last_before + resumed.first_after->ns) / 2});
  EXPECT_EQ(in_gap.status, timesync::LookupStatus::kGap) << to_string(in_gap.status);

  // Ctrl-C (SIGTERM) ends the node cleanly.
  EXPECT_EQ(node->stop(), 0);
}

}  // namespace
}  // namespace ravon::drivers::dds

namespace ravon::drivers::dds {
namespace {

TEST(TwoProcesses, NodeOnAMockDspPublishesWhatTheDecoderAndKinematicsMake) {
  dds_testing::use_loopback_config();
  auto participant = Participant::create();
  ASSERT_TRUE(participant) << participant.error().message;
  OdometrySubscriberConfig config;
  config.topic = dds_testing::private_topic("/odom_can");
  config.gaps = kTolerantGaps;
  OdometryCollector collected;
  auto subscriber = OdometrySubscriber::create(*participant, config, collected.handlers());
  ASSERT_TRUE(subscriber) << subscriber.error().message;

  constexpr double kRate = 100;
  constexpr double kLineSpeed = 1.0;
  const std::string health_topic = dds_testing::private_topic("/time_health");
  auto health_topic_entity = Topic<TimeHealthMsg>::create(*participant, dds_topic_name(health_topic).value());
  ASSERT_TRUE(health_topic_entity);
  auto health = Reader<TimeHealthMsg>::create(*participant, *health_topic_entity, QosProfile::kStatus);
  ASSERT_TRUE(health);
  ChildProcess node({RAVON_ODOM_NODE, "--source", "mock-can", "--topic", config.topic, "--time-health-topic",
                     health_topic, "--drive", "line", "--speed", std::to_string(kLineSpeed), "--rate",
                     std::to_string(kRate)});
  ASSERT_TRUE(collected.wait_for([](const auto& s, const auto&) { return s.size() >= 150; }, 30s))
      << "received " << collected.sample_count();
  EXPECT_EQ(node.stop(), 0);
  // The node maps the DSP's clock onto system time and says how well (clock "dsp" on /time_health).
  std::optional<TimeHealth> last_health;
  auto taken = health->take([&](const TimeHealthMsg& message, const dds_sample_info_t&) {
    auto state = time_health_from_ros(message);
    ASSERT_TRUE(state) << state.error().message;
    last_health = std::move(*state);
  });
  ASSERT_TRUE(taken);
  ASSERT_TRUE(last_health) << "no time health from the node";
  EXPECT_EQ(last_health->clock, "dsp");
  EXPECT_GT(last_health->samples, 0u);
  std::printf("dsp clock mapping: ready %d, error bound %.3f ms after %llu samples\n",
              last_health->ready ? 1 : 0, static_cast<double>(last_health->error_bound_ns) * 1e-6,
              static_cast<unsigned long long>(last_health->samples));

  const auto received = collected.samples();
  ASSERT_TRUE(collected.gaps().empty()) << to_string(collected.gaps()[0].cause);
  for (std::size_t i = 1; i < received.size(); ++i) {
    const auto& s = received[i].sample;
    EXPECT_NEAR(s.pose.y, 0, 1e-9) << i;
    EXPECT_NEAR(s.pose.yaw, 0, 1e-9) << i;
    EXPECT_GE(s.pose.x, received[i - 1].sample.pose.x) << i;
    EXPECT_GT(s.stamps.system->ns, received[i - 1].sample.stamps.system->ns) << i;
    // Stamped with the DSP time mapped onto system time: a little before the node wrote the sample.
    const std::int64_t stamp_to_write_ns = received[i].reception.written.ns - s.stamps.system->ns;
    EXPECT_GT(stamp_to_write_ns, -1'000'000) << i;
    EXPECT_LT(stamp_to_write_ns, 200'000'000) << i;
  }
  // The mock DSP rolls the wheels kLineSpeed / kRate per sample; the encoders count whole ticks.
  const double mean_step = (received.back().sample.pose.x - received.front().sample.pose.x) /
                           static_cast<double>(received.size() - 1);
  EXPECT_NEAR(mean_step, kLineSpeed / kRate, 0.05 * kLineSpeed / kRate);
  EXPECT_GT(received.back().sample.covariance[0], received.front().sample.covariance[0]);
}

}  // namespace
}  // namespace ravon::drivers::dds
