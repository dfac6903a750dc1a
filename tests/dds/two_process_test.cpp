// ravon-odom-node in a child process publishes over loopback; this process subscribes. Measures the
// publish-to-receive latency (printed, not asserted), then kills the node, sees the gap flagged,
// restarts it and receives again.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "drivers/dds/odometry_subscriber.hpp"
#include "drivers/dds/status_conversion.hpp"
#include "loopback.hpp"
#include "odometry_collector.hpp"

namespace ravon::drivers::dds {
namespace {

using namespace std::chrono_literals;
using dds_testing::ChildProcess;
using dds_testing::OdometryCollector;
using dds_testing::ReceivedOdometry;

constexpr double kSpeed = 1.0;
constexpr double kYawRate = 0.5;
constexpr std::size_t kSamples = 300;  // 3 s at 100 Hz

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

TEST(TwoProcesses, OdometryFromAnotherProcessSurvivesARestartOfTheNode) {
  dds_testing::use_loopback_config();
  auto participant = Participant::create();
  ASSERT_TRUE(participant) << participant.error().message;
  OdometrySubscriberConfig config;
  config.topic = dds_testing::private_topic("/odom");
  config.gaps = StreamGapConfig{300'000'000, 100'000'000};
  OdometryCollector collected;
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

  std::vector<double> latency_ms;
  for (const auto& r : first_run)
    latency_ms.push_back(static_cast<double>(r.reception.received.ns - r.reception.written.ns) * 1e-6);
  std::printf("publish-to-receive latency over %zu samples: p50 %.3f ms, p99 %.3f ms, max %.3f ms\n",
              latency_ms.size(), percentile(latency_ms, 0.5), percentile(latency_ms, 0.99),
              percentile(latency_ms, 1.0));
  RecordProperty("latency_p50_ms", std::to_string(percentile(latency_ms, 0.5)));
  RecordProperty("latency_p99_ms", std::to_string(percentile(latency_ms, 0.99)));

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
  // The node says that the DSP clock is not mapped yet: its stamps are host arrival times.
  std::size_t health_samples = 0;
  auto taken = health->take([&](const TimeHealthMsg& message, const dds_sample_info_t&) {
    const auto state = time_health_from_ros(message);
    ASSERT_TRUE(state) << state.error().message;
    EXPECT_EQ(state->clock, "dsp");
    EXPECT_FALSE(state->ready);
    ++health_samples;
  });
  ASSERT_TRUE(taken);
  EXPECT_GE(health_samples, 1u);

  const auto received = collected.samples();
  ASSERT_TRUE(collected.gaps().empty()) << to_string(collected.gaps()[0].cause);
  for (std::size_t i = 1; i < received.size(); ++i) {
    const auto& s = received[i].sample;
    EXPECT_NEAR(s.pose.y, 0, 1e-9) << i;
    EXPECT_NEAR(s.pose.yaw, 0, 1e-9) << i;
    EXPECT_GE(s.pose.x, received[i - 1].sample.pose.x) << i;
    EXPECT_GT(s.stamps.system->ns, received[i - 1].sample.stamps.system->ns) << i;
  }
  // The mock DSP rolls the wheels kLineSpeed / kRate per sample; the encoders count whole ticks.
  const double mean_step = (received.back().sample.pose.x - received.front().sample.pose.x) /
                           static_cast<double>(received.size() - 1);
  EXPECT_NEAR(mean_step, kLineSpeed / kRate, 0.05 * kLineSpeed / kRate);
  EXPECT_GT(received.back().sample.covariance[0], received.front().sample.covariance[0]);
}

}  // namespace
}  // namespace ravon::drivers::dds
