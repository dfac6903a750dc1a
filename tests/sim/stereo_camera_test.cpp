// SimStereoCamera as a hal::StereoCamera: the whole scenario then end of stream, paced playback, and stop()
// from another thread.
#include "mocks/sim/stereo_camera.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "sim_test_config.hpp"

namespace ravon::mocks::sim {
namespace {

using std::chrono::milliseconds;

std::shared_ptr<SimWorld> make_world(double frame_rate_hz) {
  SimConfig config = testing::small_config(51);
  config.rig.frame_rate_hz = frame_rate_hz;
  auto world = SimWorld::create(config);
  EXPECT_TRUE(world) << world.error().message;
  return world ? std::shared_ptr<SimWorld>(std::move(*world)) : nullptr;
}

TEST(SimStereoCamera, DeliversTheWholeScenarioThenEndOfStream) {
  auto world = make_world(4);
  ASSERT_TRUE(world);
  SimStereoCamera camera(world, Playback::kAsFastAsRead);
  auto early = camera.receive(milliseconds(10));
  ASSERT_FALSE(early);
  EXPECT_EQ(early.error().code, hal::ErrorCode::kStopped);
  ASSERT_TRUE(camera.start());
  std::uint64_t count = 0;
  for (;; ++count) {
    auto frame = camera.receive(milliseconds(100));
    if (!frame) {
      EXPECT_EQ(frame.error().code, hal::ErrorCode::kEndOfStream) << frame.error().message;
      break;
    }
    EXPECT_EQ(frame->sequence, count);
    EXPECT_EQ(frame->left.image.width(), 160);
    EXPECT_EQ(frame->left.image.format(), hal::PixelFormat::kMono8);
    EXPECT_EQ(frame->left.stamps.device, world->frame_stamps(count).device);
    const auto truth = camera.last_truth();
    ASSERT_TRUE(truth);
    EXPECT_EQ(truth->index, count);
  }
  EXPECT_EQ(count, world->frame_count());
  EXPECT_EQ(camera.statistics().frames, count);
}

TEST(SimStereoCamera, PacedPlaybackWaitsForEachFramesArrival) {
  auto world = make_world(1);
  ASSERT_TRUE(world);
  SimStereoCamera camera(world, Playback::kPaced);
  const auto started = std::chrono::steady_clock::now();
  ASSERT_TRUE(camera.start());
  ASSERT_TRUE(camera.receive(milliseconds(3000)));
  // The next frame is due about a second after the start: a 1 ms wait times out.
  auto too_soon = camera.receive(milliseconds(1));
  ASSERT_FALSE(too_soon);
  EXPECT_EQ(too_soon.error().code, hal::ErrorCode::kTimeout);
  ASSERT_TRUE(camera.receive(milliseconds(3000)));
  ASSERT_TRUE(camera.receive(milliseconds(3000)));
  // Frame 2 cannot come before its arrival stamp's distance from frame 0's, counted from start().
  const auto waited = std::chrono::steady_clock::now() - started;
  const std::int64_t spacing =
      world->frame_stamps(2).host_arrival.ns - world->frame_stamps(0).host_arrival.ns;
  EXPECT_GE(std::chrono::duration_cast<std::chrono::nanoseconds>(waited).count(), spacing);
}

TEST(SimStereoCamera, StopWakesAWaitingReceive) {
  auto world = make_world(0.2);  // a frame every 5 s
  ASSERT_TRUE(world);
  SimStereoCamera camera(world, Playback::kPaced);
  ASSERT_TRUE(camera.start());
  ASSERT_TRUE(camera.receive(milliseconds(1000)));
  std::thread stopper([&] {
    std::this_thread::sleep_for(milliseconds(50));
    camera.stop();
  });
  auto waiting = camera.receive(milliseconds(10'000));
  stopper.join();
  ASSERT_FALSE(waiting);
  EXPECT_EQ(waiting.error().code, hal::ErrorCode::kStopped);
}

}  // namespace
}  // namespace ravon::mocks::sim
