#include "fake_stereo/frame_library.hpp"

#include <gtest/gtest.h>

#include "fake_stereo/synthetic_stereo_source.hpp"

namespace ravon::fake_stereo {
namespace {

FrameLibrary synthetic_library(std::size_t frames, double rate_hz) {
  SyntheticOptions options;
  options.width = 32;
  options.height = 8;
  options.frames = frames;
  options.rate_hz = rate_hz;
  SyntheticStereoSource source(options);
  auto library = FrameLibrary::read(source, 0, 100);
  EXPECT_TRUE(library) << library.error().message;
  return std::move(*library);
}

TEST(FrameLibrary, ReadsTheSourcePixelsAndItsRate) {
  const FrameLibrary library = synthetic_library(4, 20.0);
  ASSERT_EQ(library.frames().size(), 4u);
  EXPECT_EQ(library.source_period_ns(), 50'000'000);
  EXPECT_EQ(library.frames()[2].left[3 * 32 + 5], synthetic_pixel(5, 3, 2, false));
  EXPECT_EQ(library.frames()[2].right[3 * 32 + 5], synthetic_pixel(5, 3, 2, true));
}

TEST(FrameLibrary, ConsecutiveFrameBoundariesServeConsecutiveFramesWithIncreasingStamps) {
  const FrameLibrary library = synthetic_library(4, 20.0);
  const std::int64_t period = 50'000'000;
  const std::int64_t base = 1'700'000'000'000'000'000 / period * period;  // a boundary of the wall clock
  std::uint64_t last_stamp = 0;
  for (std::int64_t k = 0; k < 12; ++k) {
    // Filled after the boundary, as the fake camera's thread is, sometimes late by most of a period.
    const ServedFrame served =
        library.select(base + k * period + (k % 2 == 0 ? 3'000'000 : 45'000'000), period);
    EXPECT_EQ(served.index, static_cast<std::size_t>((base / period + k) % 4));
    if (k > 0) {
      EXPECT_GT(served.device_ns, last_stamp);
    }
    last_stamp = served.device_ns;
    const auto found = library.frame_for_stamp(served.device_ns);
    ASSERT_TRUE(found);
    EXPECT_EQ(*found, served.index);
  }
}

TEST(FrameLibrary, AStampBetweenFramesIsNoFrame) {
  const FrameLibrary library = synthetic_library(4, 20.0);
  EXPECT_FALSE(library.frame_for_stamp(static_cast<std::uint64_t>(library.frames()[1].stamp_ns + 1)));
}

TEST(FrameLibrary, RefusesASourceWithoutFrames) {
  SyntheticOptions options;
  options.frames = 0;
  SyntheticStereoSource source(options);
  EXPECT_FALSE(FrameLibrary::read(source, 0, 10));
}

}  // namespace
}  // namespace ravon::fake_stereo
