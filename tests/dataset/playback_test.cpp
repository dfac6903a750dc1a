// Real-time pacing and stopping from another thread. No timed assertions: only the order of events.
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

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

// Frames handed to and dropped on a consumer thread stay intact while the camera reads on (checked under
// TSan).
TEST(Playback, FramesDroppedOnAnotherThreadStayIntact) {
  testing::TempFolder temp;
  testing::write_png(temp.path() / "a.png", testing::test_image(64, 48, 3));
  StereoDataset dataset;
  dataset.description = "many pairs";
  for (std::int64_t i = 0; i < 40; ++i) {
    PlaybackPair pair;
    pair.left_file = pair.right_file = temp.path() / "a.png";
    pair.left_stamps = pair.right_stamps = dataset_stamps(i);
    pair.sequence = static_cast<std::uint64_t>(i);
    dataset.pairs.push_back(pair);
  }
  PlaybackStereoCamera camera(std::move(dataset));
  ASSERT_TRUE(camera.start());
  std::mutex mutex;
  std::condition_variable ready;
  std::vector<hal::StereoFrame> handed_over;
  bool done = false;
  std::uint64_t checksum = 0;
  std::thread consumer([&] {
    std::unique_lock lock(mutex);
    while (!done || !handed_over.empty()) {
      ready.wait(lock, [&] { return done || !handed_over.empty(); });
      while (!handed_over.empty()) {
        checksum += handed_over.back().left.image.row(47)[63];
        handed_over.pop_back();
      }
    }
  });
  for (int i = 0; i < 40; ++i) {
    auto frame = camera.receive(0ms);
    ASSERT_TRUE(frame) << frame.error().message;
    std::lock_guard lock(mutex);
    handed_over.push_back(std::move(*frame));
    ready.notify_one();
  }
  {
    std::lock_guard lock(mutex);
    done = true;
    ready.notify_one();
  }
  consumer.join();
  EXPECT_EQ(checksum, 40u * testing::test_image(64, 48, 3).at<std::uint8_t>(47, 63));
  EXPECT_EQ(camera.statistics().frames, 40u);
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
