// Every ravon writer against the two readers a ROS 2 node makes, each on a participant of its own on
// loopback: the default QoS (reliable, volatile, keep-last 10) and rclcpp::SensorDataQoS() (best-effort,
// volatile, keep-last 5). Both must match and receive; and a reliable reader that stops taking samples must
// not hold the writer up. The local map must also reach a transient-local map reader (nav2's) that joins
// late.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "drivers/dds/occupancy_grid_conversion.hpp"
#include "drivers/dds/occupancy_grid_publisher.hpp"
#include "drivers/dds/odometry_publisher.hpp"
#include "drivers/dds/ros_time.hpp"
#include "drivers/dds/vo_publisher.hpp"
#include "foreign_reader.hpp"
#include "loopback.hpp"
#include "occupancy_grid_pattern.hpp"

namespace ravon::drivers::dds {
namespace {

using namespace std::chrono_literals;
using dds_testing::private_topic;

using dds_testing::ForeignReader;
using dds_testing::Ros2Reader;

// Publishes every 10 ms until the reader has a sample (5 s at most); the samples taken.
template <TopicMessage Message, typename Publish, typename OnSample>
std::size_t publish_until_received(ForeignReader<Message>& reader, Publish publish, OnSample on_sample) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  std::size_t taken = 0;
  while (taken == 0 && std::chrono::steady_clock::now() < deadline) {
    EXPECT_TRUE(publish());
    std::this_thread::sleep_for(10ms);
    taken += reader.take(on_sample);
  }
  return taken;
}

class Participants : public ::testing::Test {
 protected:
  void SetUp() override {
    dds_testing::use_loopback_config();
    writers.emplace(Participant::create().value());
    readers.emplace(Participant::create().value());
  }
  std::optional<Participant> writers, readers;
};

TEST_F(Participants, EveryProfileIsReliableKeepLastWithABoundedBlockingTime) {
  for (const QosProfile profile : {QosProfile::kStream, QosProfile::kStatus}) {
    const QosPtr qos = make_qos(profile);
    dds_reliability_kind_t reliability{};
    dds_duration_t max_blocking = 0;
    ASSERT_TRUE(dds_qget_reliability(qos.get(), &reliability, &max_blocking));
    EXPECT_EQ(reliability, DDS_RELIABILITY_RELIABLE);
    EXPECT_LE(max_blocking, DDS_MSECS(5)) << "a stalled reader may hold the writer up this long";
    EXPECT_GT(max_blocking, 0);
    dds_history_kind_t history{};
    std::int32_t depth = 0;
    ASSERT_TRUE(dds_qget_history(qos.get(), &history, &depth));
    EXPECT_EQ(history, DDS_HISTORY_KEEP_LAST);
    EXPECT_GE(depth, 10);
  }
}

TEST_F(Participants, TheMapProfileIsReliableTransientLocalKeepLastOne) {
  const QosPtr qos = make_qos(QosProfile::kMap);
  dds_reliability_kind_t reliability{};
  dds_duration_t max_blocking = 0;
  ASSERT_TRUE(dds_qget_reliability(qos.get(), &reliability, &max_blocking));
  EXPECT_EQ(reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(max_blocking, std::chrono::nanoseconds(kMaxBlockingTime).count());
  dds_durability_kind_t durability{};
  ASSERT_TRUE(dds_qget_durability(qos.get(), &durability));
  EXPECT_EQ(durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_history_kind_t history{};
  std::int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(qos.get(), &history, &depth));
  EXPECT_EQ(history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 1);
}

class Ros2ReaderMatches : public Participants, public ::testing::WithParamInterface<Ros2Reader> {};

TEST_P(Ros2ReaderMatches, TheWheelOdometry) {
  const std::string topic = private_topic("/odom");
  auto publisher = OdometryPublisher::create(*writers, {topic, {}}).value();
  ForeignReader<OdometryMsg> reader(*readers, topic, GetParam());
  hal::OdometrySample sample;
  sample.stamps.system = hal::SystemTime{5'000'000'000};
  sample.pose = {1.25, -0.5, 0.25};
  const std::size_t taken = publish_until_received(
      reader,
      [&] {
        sample.stamps.system->ns += 10'000'000;
        return publisher.publish(sample).has_value();
      },
      [&](const OdometryMsg& got) {
        EXPECT_EQ(got.pose.pose.position.x, 1.25);
        EXPECT_STREQ(got.child_frame_id, "base_link");
      });
  EXPECT_GT(taken, 0u) << "nothing received";
  EXPECT_EQ(reader.incompatible_qos(), 0u);
  EXPECT_EQ(publisher.subscribers(), 1u);
}

TEST_P(Ros2ReaderMatches, TheVoPoseTransformAndStatus) {
  const VoPublisherConfig config{
      private_topic("/vo/odom"), private_topic("/vo/status"), private_topic("/tf"), {}};
  auto publisher = VoPublisher::create(*writers, config).value();
  ForeignReader<OdometryMsg> poses(*readers, config.pose_topic, GetParam());
  ForeignReader<TfMessageMsg> transforms(*readers, config.tf_topic, GetParam());
  ForeignReader<VoStatusMsg> statuses(*readers, config.status_topic, GetParam());
  VoPose pose;
  pose.stamp = hal::SystemTime{9'000'000'000};
  pose.world_from_body.translation = {1, 2, 3};
  EXPECT_GT(publish_until_received(
                poses, [&] { return publisher.publish(pose).has_value(); },
                [](const OdometryMsg& got) { EXPECT_EQ(got.pose.pose.position.z, 3); }),
            0u)
      << "no pose received";
  EXPECT_GT(publish_until_received(
                transforms, [&] { return publisher.publish(pose).has_value(); },
                [](const TfMessageMsg& got) {
                  ASSERT_EQ(got.transforms._length, 1u);
                  EXPECT_EQ(got.transforms._buffer[0].transform.translation.z, 3);
                }),
            0u)
      << "no transform received";
  EXPECT_GT(publish_until_received(
                statuses,
                [&] {
                  return publisher.publish(VoStatus{pose.stamp, 100, 10, 80, VoHealth::kOk}).has_value();
                },
                [](const VoStatusMsg& got) { EXPECT_EQ(got.inliers, 80u); }),
            0u)
      << "no status received";
  EXPECT_EQ(poses.incompatible_qos(), 0u);
  EXPECT_EQ(transforms.incompatible_qos(), 0u);
  EXPECT_EQ(statuses.incompatible_qos(), 0u);
}

TEST_P(Ros2ReaderMatches, TheTimeHealth) {
  const std::string topic = private_topic("/time_health");
  auto publisher = TimeHealthPublisher::create(*writers, topic).value();
  ForeignReader<TimeHealthMsg> reader(*readers, topic, GetParam());
  TimeHealth health;
  health.stamp = hal::SystemTime{3'000'000'000};
  health.clock = "dsp";
  health.ready = true;
  EXPECT_GT(publish_until_received(
                reader, [&] { return publisher.publish(health).has_value(); },
                [](const TimeHealthMsg& got) { EXPECT_TRUE(got.ready); }),
            0u)
      << "nothing received";
  EXPECT_EQ(reader.incompatible_qos(), 0u);
}

TEST_P(Ros2ReaderMatches, TheLocalMap) {
  const std::string topic = private_topic("/local_map");
  auto publisher = OccupancyGridPublisher::create(*writers, {topic}).value();
  ForeignReader<OccupancyGridMsg> reader(*readers, topic, GetParam());
  const OccupancyGridMessage grid = dds_testing::known_grid();
  EXPECT_GT(publish_until_received(
                reader, [&] { return publisher.publish(grid).has_value(); },
                [&](const OccupancyGridMsg& got) {
                  ASSERT_EQ(got.data._length, grid.cells.size());
                  EXPECT_EQ(got.data._buffer[2], kOccupiedCell);
                }),
            0u)
      << "nothing received";
  EXPECT_EQ(reader.incompatible_qos(), 0u);
}

INSTANTIATE_TEST_SUITE_P(BothKinds, Ros2ReaderMatches,
                         ::testing::Values(Ros2Reader::kDefault, Ros2Reader::kSensorData),
                         [](const auto& param_info) { return dds_testing::name_of(param_info.param); });

// As nav2 subscribes to a map: transient-local, so that it gets the newest grid written before it joined.
TEST_F(Participants, ANav2MapReaderThatJoinsLateGetsTheNewestGrid) {
  const std::string topic = private_topic("/local_map_late");
  auto publisher = OccupancyGridPublisher::create(*writers, {topic}).value();
  OccupancyGridMessage grid = dds_testing::known_grid();
  ASSERT_TRUE(publisher.publish(grid));
  grid.stamp_ns += 100'000'000;
  grid.cells[0] = kOccupiedCell;
  ASSERT_TRUE(publisher.publish(grid));

  ForeignReader<OccupancyGridMsg> reader(*readers, topic, Ros2Reader::kMap);
  std::vector<OccupancyGridMessage> received;
  const auto take = [&] {
    reader.take(
        [&](const OccupancyGridMsg& got) { received.push_back(occupancy_grid_from_ros(got).value()); });
  };
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (received.empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(1ms);
    take();
  }
  std::this_thread::sleep_for(100ms);
  take();
  ASSERT_EQ(received.size(), 1u) << "only the newest grid is kept for a reader to come";
  EXPECT_EQ(received[0].stamp_ns, grid.stamp_ns);
  EXPECT_EQ(received[0].cells, grid.cells);
  EXPECT_EQ(reader.incompatible_qos(), 0u);
}

// Writes `count` odometry samples as fast as it can, timing each write; `live` takes after every write.
struct Writes {
  std::vector<double> ms;  // sorted
  std::size_t failed = 0;
  std::size_t live_taken = 0;
  std::int64_t live_last_ns = 0;
  double total_ms() const { return std::accumulate(ms.begin(), ms.end(), 0.0); }
  double max_ms() const { return ms.back(); }
};

Writes write_fast(OdometryPublisher& publisher, std::int64_t count, ForeignReader<OdometryMsg>& live) {
  Writes writes;
  const auto take_live = [&] {
    writes.live_taken +=
        live.take([&](const OdometryMsg& got) { writes.live_last_ns = from_ros_time(got.header.stamp).ns; });
  };
  hal::OdometrySample sample;
  for (std::int64_t k = 1; k <= count; ++k) {
    sample.stamps.system = hal::SystemTime{k * 1'000'000};
    sample.pose.x = 0.001 * static_cast<double>(k);
    const auto start = std::chrono::steady_clock::now();
    if (!publisher.publish(sample)) ++writes.failed;
    writes.ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    take_live();
  }
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (writes.live_last_ns != count * 1'000'000 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(5ms);
    take_live();
  }
  std::sort(writes.ms.begin(), writes.ms.end());
  std::printf("%lld writes, %zu failed, p50 %.3f ms, p99 %.3f ms, max %.3f ms, total %.0f ms\n",
              static_cast<long long>(count), writes.failed, writes.ms[writes.ms.size() / 2],
              writes.ms[writes.ms.size() * 99 / 100], writes.max_ms(), writes.total_ms());
  return writes;
}

// The margin over the bound is for a loaded 2-core machine's scheduling.
constexpr double kHeldUpMs = 50;

// A ROS 2 default reader that matched and then never takes: it keeps its 10 newest and acknowledges the rest,
// so no write waits, and a SensorData reader beside it goes on receiving.
TEST_F(Participants, AStalledRos2DefaultReaderNeverHoldsTheWriterUp) {
  const std::string topic = private_topic("/odom_stalled");
  auto publisher = OdometryPublisher::create(*writers, {topic, {}}).value();
  ForeignReader<OdometryMsg> stalled(*readers, topic, Ros2Reader::kDefault);
  ForeignReader<OdometryMsg> live(*readers, topic, Ros2Reader::kSensorData);
  ASSERT_TRUE(publisher.wait_for_subscribers(2, 5s)) << "the reliable reader did not match";
  constexpr std::int64_t kWrites = 2000;  // far more than either reader or the writer keeps
  const Writes writes = write_fast(publisher, kWrites, live);
  EXPECT_EQ(writes.failed, 0u);
  EXPECT_LT(writes.max_ms(), kHeldUpMs) << "a write was held up";
  EXPECT_LT(writes.total_ms(), 0.5 * kWrites) << "the writes were held up";
  EXPECT_EQ(stalled.matched_writers(), 1u);
  std::int64_t newest = 0;
  EXPECT_EQ(stalled.take([&](const OdometryMsg& got) { newest = from_ros_time(got.header.stamp).ns; }), 10u)
      << "it holds its history's depth";
  EXPECT_EQ(newest, kWrites * 1'000'000) << "and the newest samples";
  EXPECT_GT(writes.live_taken, 0u);
  EXPECT_EQ(writes.live_last_ns, kWrites * 1'000'000) << "the live reader did not get the last sample";
}

// The worst a reliable reader can do, a full keep-all history: each write gives up after the blocking
// bound and reports it (Cyclone's local delivery retries every 10 ms, so in process the bound is 10 ms).
TEST_F(Participants, AStalledKeepAllReaderHoldsEachWriteOnlyForTheBlockingBound) {
  const std::string topic = private_topic("/odom_full");
  auto publisher = OdometryPublisher::create(*writers, {topic, {}}).value();
  ForeignReader<OdometryMsg> stalled(*readers, topic, Ros2Reader::kKeepAllFull);
  ForeignReader<OdometryMsg> live(*readers, topic, Ros2Reader::kSensorData);
  ASSERT_TRUE(publisher.wait_for_subscribers(2, 5s)) << "the reliable reader did not match";
  constexpr std::int64_t kWrites = 100;
  const Writes writes = write_fast(publisher, kWrites, live);
  EXPECT_LT(writes.max_ms(), kHeldUpMs) << "a write was held up beyond the bound";
  EXPECT_GT(writes.failed, 0u) << "the writes that could not be delivered say so";
  EXPECT_EQ(stalled.take([](const OdometryMsg&) {}), 10u) << "its resource limit";
}

}  // namespace
}  // namespace ravon::drivers::dds
