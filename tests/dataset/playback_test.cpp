// Real-time pacing and stopping from another thread. No timed assertions: only the order of events.
#include <gtest/gtest.h>

#include <thread>

#include "mocks/dataset/playback_stereo_camera.hpp"
#include "temp_folder.hpp"

namespace ravon::mocks::dataset {
namespace {

using namespace std::chrono_literals;

// Pairs 10 s apart in data time, so a paced camera never releases the second one during a test.
StereoDataset two_pairs(const std::filesystem::path& folder) {
  testing::write_png(folder / "a.png", testing::test_image(8, 6, 1));
  StereoDataset dataset;
  dataset.description = "test pairs";
  for (std::int64_t i = 0; i < 2; ++i) {
    PlaybackPair pair;
    pair.left_file = pair.right_file = folder / "a.png";
    pair.left_stamps = pair.right_stamps = dataset_stamps(5'000'000'000 + i * 10'000'000'000);
    pair.sequence = static_cast<std::uint64_t>(i);
    dataset.pairs.push_back(pair);
  }
  return dataset;
}

TEST(Playback, ReceiveBeforeStartIsStopped) {
  testing::TempFolder temp;
  PlaybackStereoCamera camera(two_pairs(temp.path()));
  auto frame = camera.receive(0ms);
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, hal::ErrorCode::kStopped);
}

TEST(Playback, RealTimeReleasesTheFirstPairAndTimesOutOnTheNext) {
  testing::TempFolder temp;
  PlaybackStereoCamera camera(two_pairs(temp.path()), {Pacing::kRealTime, 1.0});
  ASSERT_TRUE(camera.start());
  auto first = camera.receive(1000ms);
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_EQ(first->left.stamps.host_arrival.ns, 5'000'000'000);  // stamps stay the data's own
  auto second = camera.receive(1ms);
  ASSERT_FALSE(second);
  EXPECT_EQ(second.error().code, hal::ErrorCode::kTimeout);
}

TEST(Playback, FastPlaybackIgnoresTheStampGap) {
  testing::TempFolder temp;
  PlaybackStereoCamera camera(two_pairs(temp.path()));
  ASSERT_TRUE(camera.start());
  ASSERT_TRUE(camera.receive(0ms));
  auto second = camera.receive(0ms);
  ASSERT_TRUE(second) << second.error().message;
  EXPECT_EQ(second->sequence, 1u);
  EXPECT_EQ(camera.receive(0ms).error().code, hal::ErrorCode::kEndOfStream);
}

TEST(Playback, StopWakesAWaitingReceive) {
  testing::TempFolder temp;
  PlaybackStereoCamera camera(two_pairs(temp.path()), {Pacing::kRealTime, 1.0});
  ASSERT_TRUE(camera.start());
  ASSERT_TRUE(camera.receive(1000ms));
  std::thread stopper([&] {
    std::this_thread::sleep_for(20ms);
    camera.stop();
  });
  auto waiting = camera.receive(60'000ms);
  stopper.join();
  ASSERT_FALSE(waiting);
  EXPECT_EQ(waiting.error().code, hal::ErrorCode::kStopped);
}

TEST(Playback, ABadSpeedIsAConfigError) {
  testing::TempFolder temp;
  PlaybackStereoCamera camera(two_pairs(temp.path()), {Pacing::kRealTime, 0.0});
  auto started = camera.start();
  ASSERT_FALSE(started);
  EXPECT_EQ(started.error().code, hal::ErrorCode::kConfig);
}

}  // namespace
}  // namespace ravon::mocks::dataset
