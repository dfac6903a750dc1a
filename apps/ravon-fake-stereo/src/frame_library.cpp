#include "fake_stereo/frame_library.hpp"

#include <algorithm>
#include <chrono>

namespace ravon::fake_stereo {
namespace {

std::vector<std::uint8_t> copy_pixels(const hal::Image& image) {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(image.width()) *
                                   static_cast<std::size_t>(image.height()));
  for (int y = 0; y < image.height(); ++y) {
    std::copy_n(image.row(y), image.width(), pixels.begin() + static_cast<std::ptrdiff_t>(y) * image.width());
  }
  return pixels;
}

std::int64_t to_ns(const hal::DeviceTime& time) {
  const std::uint64_t rate = std::max<std::uint64_t>(time.ticks_per_second, 1);
  const std::uint64_t seconds = time.ticks / rate;
  const std::uint64_t rest = time.ticks % rate;
  return static_cast<std::int64_t>(seconds * 1'000'000'000u + rest * 1'000'000'000u / rate);
}

}  // namespace

hal::Result<FrameLibrary> FrameLibrary::read(hal::StereoCamera& source, std::size_t first,
                                             std::size_t max_frames) {
  FrameLibrary library;
  if (auto status = source.start(); !status) return tl::unexpected(status.error());
  for (std::size_t seen = 0; library.frames_.size() < max_frames; ++seen) {
    auto pair = source.receive(std::chrono::seconds(10));
    if (!pair && pair.error().code == hal::ErrorCode::kEndOfStream) break;
    if (!pair) {
      source.stop();
      return hal::make_error(pair.error().code,
                             "reading source frame " + std::to_string(seen) + ": " + pair.error().message);
    }
    if (seen < first) continue;
    const hal::Image& left = pair->left.image;
    const hal::Image& right = pair->right.image;
    if (left.format() != hal::PixelFormat::kMono8 || right.format() != hal::PixelFormat::kMono8) {
      source.stop();
      return hal::make_error(hal::ErrorCode::kInvalidData, "source frame " + std::to_string(seen) +
                                                               " is not Mono8; the fake cameras serve Mono8");
    }
    if (library.frames_.empty()) {
      library.width_ = left.width();
      library.height_ = left.height();
    }
    if (left.width() != library.width_ || left.height() != library.height_ ||
        right.width() != library.width_ || right.height() != library.height_) {
      source.stop();
      return hal::make_error(hal::ErrorCode::kInvalidData,
                             "source frame " + std::to_string(seen) + " changes the image size");
    }
    const std::int64_t stamp = to_ns(pair->left.stamps.device);
    if (!library.frames_.empty() && stamp <= library.frames_.back().stamp_ns) {
      source.stop();
      return hal::make_error(hal::ErrorCode::kInvalidData,
                             "source frame " + std::to_string(seen) + " has a stamp that does not increase");
    }
    library.frames_.push_back(LibraryFrame{copy_pixels(left), copy_pixels(right), stamp});
  }
  source.stop();
  if (library.frames_.empty())
    return hal::make_error(hal::ErrorCode::kEndOfStream, "the source has no frames");
  std::vector<std::int64_t> steps;
  for (std::size_t i = 1; i < library.frames_.size(); ++i) {
    steps.push_back(library.frames_[i].stamp_ns - library.frames_[i - 1].stamp_ns);
  }
  if (steps.empty()) {
    library.source_period_ns_ = 100'000'000;
  } else {
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                     steps.end());
    library.source_period_ns_ = steps[steps.size() / 2];
  }
  return library;
}

ServedFrame FrameLibrary::select(std::int64_t wall_ns, std::int64_t period_ns) const {
  // The boundary just passed: a camera fills its buffer after the boundary, late by up to a period when
  // the host is busy, and never fills twice within one period.
  const std::int64_t tick = wall_ns / period_ns;
  const auto count = static_cast<std::int64_t>(frames_.size());
  const std::int64_t index = tick % count;
  const std::int64_t cycle = tick / count;
  return ServedFrame{
      static_cast<std::size_t>(index),
      static_cast<std::uint64_t>(frames_[static_cast<std::size_t>(index)].stamp_ns + cycle * cycle_ns())};
}

// One cycle spans the source and one more step, so the stamps keep increasing when it repeats.
std::int64_t FrameLibrary::cycle_ns() const {
  return frames_.back().stamp_ns - frames_.front().stamp_ns + source_period_ns_;
}

std::optional<std::size_t> FrameLibrary::frame_for_stamp(std::uint64_t device_ns) const {
  const std::int64_t first = frames_.front().stamp_ns;
  const std::int64_t offset = (static_cast<std::int64_t>(device_ns) - first) % cycle_ns();
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (frames_[i].stamp_ns - first == offset) return i;
  }
  return std::nullopt;
}

}  // namespace ravon::fake_stereo
