#include "fake_stereo/synthetic_stereo_source.hpp"

namespace ravon::fake_stereo {
namespace {

constexpr int kDisparity = 12;

std::uint32_t mix(std::uint32_t value) {
  value ^= value >> 16;
  value *= 0x7feb352dU;
  value ^= value >> 15;
  value *= 0x846ca68bU;
  value ^= value >> 16;
  return value;
}

}  // namespace

std::uint8_t synthetic_pixel(int x, int y, std::size_t index, bool right) {
  // A scene moving 3 px per frame: blocks of noise over a gradient; the right view sees it shifted.
  const int scene_x = x + static_cast<int>(index) * 3 + (right ? kDisparity : 0);
  const auto block = static_cast<std::uint32_t>((scene_x >> 3) * 7919 + (y >> 3) * 104729);
  const std::uint32_t noise = mix(block) & 0x7fU;
  return static_cast<std::uint8_t>((noise + static_cast<std::uint32_t>(scene_x + y) / 4U) & 0xffU);
}

hal::Status SyntheticStereoSource::start() {
  if (options_.width <= 0 || options_.height <= 0 || options_.rate_hz <= 0) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "synthetic source: width, height and rate must be positive");
  }
  running_ = true;
  return {};
}

hal::Result<hal::StereoFrame> SyntheticStereoSource::receive(std::chrono::milliseconds) {
  if (!running_) return hal::make_error(hal::ErrorCode::kStopped, "synthetic source is not started");
  if (next_ >= options_.frames)
    return hal::make_error(hal::ErrorCode::kEndOfStream, "synthetic source ended");
  hal::StereoFrame pair;
  const auto stamp = static_cast<std::uint64_t>(options_.first_stamp_ns) +
                     static_cast<std::uint64_t>(static_cast<double>(next_) * 1e9 / options_.rate_hz);
  for (const bool right : {false, true}) {
    hal::CameraFrame& frame = right ? pair.right : pair.left;
    frame.image = hal::Image::allocate(options_.width, options_.height, hal::PixelFormat::kMono8);
    std::uint8_t* pixels = frame.image.mutable_data();
    for (int y = 0; y < options_.height; ++y) {
      for (int x = 0; x < options_.width; ++x) {
        pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(options_.width) +
               static_cast<std::size_t>(x)] = synthetic_pixel(x, y, next_, right);
      }
    }
    frame.stamps.device = hal::DeviceTime{stamp, 1'000'000'000, 64};
    frame.stamps.host_arrival = hal::HostTime{static_cast<std::int64_t>(stamp)};
    frame.frame_id = next_;
  }
  pair.sequence = next_++;
  ++statistics_.frames;
  return pair;
}

}  // namespace ravon::fake_stereo
