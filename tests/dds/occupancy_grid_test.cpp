// The local map through a real Cyclone DDS participant on loopback: OccupancyGridPublisher to a reader.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "drivers/dds/occupancy_grid_conversion.hpp"
#include "drivers/dds/occupancy_grid_publisher.hpp"
#include "drivers/dds/quaternion.hpp"
#include "loopback.hpp"
#include "occupancy_grid_pattern.hpp"

namespace ravon::drivers::dds {
namespace {

using namespace std::chrono_literals;
using dds_testing::known_grid;
using dds_testing::private_topic;

class LocalMap : public ::testing::Test {
 protected:
  void SetUp() override {
    dds_testing::use_loopback_config();
    auto created = Participant::create();
    ASSERT_TRUE(created) << created.error().message;
    participant.emplace(std::move(*created));
    auto made_topic = Topic<OccupancyGridMsg>::create(*participant, dds_topic_name(ros_topic).value());
    ASSERT_TRUE(made_topic) << made_topic.error().message;
    topic.emplace(std::move(*made_topic));
    auto made_publisher = OccupancyGridPublisher::create(*participant, {ros_topic});
    ASSERT_TRUE(made_publisher) << made_publisher.error().message;
    publisher.emplace(std::move(*made_publisher));
    auto made_reader = Reader<OccupancyGridMsg>::create(*participant, *topic, QosProfile::kMap);
    ASSERT_TRUE(made_reader) << made_reader.error().message;
    reader.emplace(std::move(*made_reader));
    ASSERT_TRUE(publisher->wait_for_subscribers(1, 5s));
  }

  // Takes until `count` grids came (up to 5 s), checking each inside the loan.
  template <typename Check>
  std::size_t receive(std::size_t count, Check check) {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    std::size_t taken = 0;
    while (taken < count && std::chrono::steady_clock::now() < deadline) {
      auto n = reader->take([&](const OccupancyGridMsg& got, const dds_sample_info_t&) { check(got); });
      EXPECT_TRUE(n) << n.error().message;
      taken += n.value_or(0);
      if (taken < count) std::this_thread::sleep_for(1ms);
    }
    return taken;
  }

  const std::string ros_topic = private_topic("/local_map");
  std::optional<Participant> participant;
  std::optional<Topic<OccupancyGridMsg>> topic;
  std::optional<OccupancyGridPublisher> publisher;
  std::optional<Reader<OccupancyGridMsg>> reader;
};

TEST_F(LocalMap, CarriesTheNamesRos2Uses) {
  EXPECT_EQ(dds_topic_name(kLocalMapTopic).value(), "rt/local_map");
  std::array<char, 256> type{};
  ASSERT_GT(dds_get_type_name(topic->get(), type.data(), type.size()), 0);
  EXPECT_STREQ(type.data(), "nav_msgs::msg::dds_::OccupancyGrid_");
}

TEST_F(LocalMap, APublishedGridIsReadBackCellForCell) {
  const OccupancyGridMessage sent = known_grid();
  ASSERT_TRUE(publisher->publish(sent));
  const std::size_t taken = receive(1, [&](const OccupancyGridMsg& got) {
    EXPECT_EQ(got.header.stamp.sec, 1'700'000'123);
    EXPECT_EQ(got.header.stamp.nanosec, 42u);
    EXPECT_STREQ(got.header.frame_id, "odom");
    EXPECT_EQ(got.info.resolution, 0.05f);
    EXPECT_EQ(got.info.width, 7u);
    EXPECT_EQ(got.info.height, 5u);
    EXPECT_EQ(got.info.origin.position.x, -3.5);
    EXPECT_EQ(got.info.origin.position.y, 2.25);
    EXPECT_EQ(got.info.origin.position.z, 0.125);
    EXPECT_EQ(got.info.origin.orientation.x, 0);
    EXPECT_EQ(got.info.origin.orientation.y, 0);
    EXPECT_DOUBLE_EQ(got.info.origin.orientation.z, std::sin(0.6 / 2));
    EXPECT_DOUBLE_EQ(got.info.origin.orientation.w, std::cos(0.6 / 2));
    ASSERT_EQ(got.data._length, sent.cells.size());
    for (std::size_t i = 0; i < sent.cells.size(); ++i) EXPECT_EQ(got.data._buffer[i], sent.cells[i]) << i;

    const auto back = occupancy_grid_from_ros(got);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->stamp_ns, sent.stamp_ns);
    EXPECT_NEAR(back->origin_yaw, sent.origin_yaw, 1e-12);
    EXPECT_EQ(back->cells, sent.cells);
  });
  EXPECT_EQ(taken, 1u);
}

TEST_F(LocalMap, RefusesAnInvalidGridSaysWhyAndWritesNothing) {
  const std::vector<std::pair<void (*)(OccupancyGridMessage&), std::string>> spoiled{
      {[](OccupancyGridMessage& g) { g.cells.pop_back(); },
       "occupancy grid: cells has 34 values, width x height = 7 x 5 = 35"},
      {[](OccupancyGridMessage& g) { g.cells[9] = 101; },
       "occupancy grid: cell 9 (row 1, column 2) is 101; a cell is -1 (unknown) or 0 (free) to 100 "
       "(occupied)"},
      {[](OccupancyGridMessage& g) { g.cells[34] = -2; },
       "occupancy grid: cell 34 (row 4, column 6) is -2; a cell is -1 (unknown) or 0 (free) to 100 "
       "(occupied)"},
      {[](OccupancyGridMessage& g) { g.resolution_m = 0; },
       "occupancy grid: resolution_m 0.000000 is not positive and finite"},
      {[](OccupancyGridMessage& g) { g.resolution_m = -0.05f; },
       "occupancy grid: resolution_m -0.050000 is not positive and finite"},
      {[](OccupancyGridMessage& g) { g.resolution_m = std::nanf(""); },
       "occupancy grid: resolution_m nan is not positive and finite"},
      {[](OccupancyGridMessage& g) { g.frame_id.clear(); }, "occupancy grid: frame_id is empty"},
      {[](OccupancyGridMessage& g) { g.origin_yaw = std::numeric_limits<double>::infinity(); },
       "occupancy grid: the origin has a value that is not finite"},
      {[](OccupancyGridMessage& g) {
         g.width = 0;
         g.cells.clear();
       },
       "occupancy grid: no cells (width x height = 0 x 5 = 0)"},
  };
  for (const auto& [spoil, expected] : spoiled) {
    OccupancyGridMessage grid = known_grid();
    spoil(grid);
    const hal::Status published = publisher->publish(grid);
    ASSERT_FALSE(published) << expected;
    EXPECT_EQ(published.error().code, hal::ErrorCode::kInvalidData);
    EXPECT_EQ(published.error().message, expected);
  }
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(reader->take([](const OccupancyGridMsg&, const dds_sample_info_t&) {}).value(), 0u)
      << "a refused grid went out";
}

}  // namespace
}  // namespace ravon::drivers::dds
