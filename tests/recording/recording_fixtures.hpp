#pragma once
// Values for recording tests: a raw calibration, stereo frames with camera-tick stamps, wheel samples
// and CAN frames that use every field.
#include <cstring>

#include "hal/calibration.hpp"
#include "hal/can.hpp"
#include "hal/stereo_frame.hpp"
#include "hal/wheels.hpp"

namespace ravon::mocks::testing {

inline hal::StereoCalibration raw_calibration(int width, int height) {
  hal::StereoCalibration calibration;
  calibration.left = {width,
                      height,
                      458.654,
                      457.296,
                      367.215,
                      248.375,
                      hal::DistortionModel::kRadialTangential,
                      {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05, 0}};
  calibration.right = {width,
                       height,
                       457.587,
                       456.134,
                       379.999,
                       255.238,
                       hal::DistortionModel::kRadialTangential,
                       {-0.28368365, 0.07451284, -0.00010473, -3.555907e-05, 0.001}};
  const double c = std::cos(0.02);
  const double s = std::sin(0.02);
  calibration.right_from_left = {{c, 0, s, 0, 1, 0, -s, 0, c}, {-0.110074, 0.000399, -0.000853}};
  calibration.body_from_left = {
      {0.0148655429818, -0.999880929698, 0.00414029679422, 0.999557249008, 0.0149672133247, 0.025715529948,
       -0.0257744366974, 0.00375618835797, 0.999660727178},
      {-0.0216401454975, -0.064676986768, 0.00981073058949}};
  return calibration;
}

inline hal::Image pattern_image(int width, int height, int seed) {
  hal::Image image = hal::Image::allocate(width, height, hal::PixelFormat::kMono8);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.mutable_data()[y * width + x] = static_cast<std::uint8_t>((x * 7 + y * 13 + seed * 29) ^ (x * y));
    }
  }
  return image;
}

// Camera ticks at 125 MHz on a 32-bit counter; system time mapped on even frames only.
inline hal::StereoFrame stereo_frame(int index, int width, int height) {
  hal::StereoFrame frame;
  const std::int64_t host = 1'700'000'000'000'000'000 + index * 50'000'000LL + 123;
  for (int side = 0; side < 2; ++side) {
    hal::CameraFrame& camera = side == 0 ? frame.left : frame.right;
    camera.image = pattern_image(width, height, index * 2 + side);
    camera.stamps.device = {static_cast<std::uint64_t>(4'000'000'000u + index * 6'250'000u + side * 17),
                            125'000'000, 32};
    camera.stamps.host_arrival.ns = host + side * 41'000;
    if (index % 2 == 0) camera.stamps.system = hal::SystemTime{host - 2'000'000 + side * 7};
    camera.frame_id = 1000 + static_cast<std::uint64_t>(index) + static_cast<std::uint64_t>(side) * 3;
  }
  frame.sequence = 10 + static_cast<std::uint64_t>(index);
  return frame;
}

inline hal::WheelSample wheel_sample(int index) {
  hal::WheelSample sample;
  sample.stamps.device = {static_cast<std::uint64_t>(65'000 + index * 1'000) % 65'536, 1'000'000, 16};
  sample.stamps.host_arrival.ns = 1'700'000'000'000'000'000 + index * 10'000'000LL;
  if (index % 3 == 0) sample.stamps.system = hal::SystemTime{sample.stamps.host_arrival.ns - 999};
  sample.sequence = 4'294'967'290u + static_cast<std::uint32_t>(index);
  sample.ticks = {index * 100LL, -index * 99LL, 9'000'000'000'000LL + index, -1};
  sample.steering_rad = {0.1 * index, -0.1 / 3.0, 1e-300, -0.0};
  sample.status = static_cast<std::uint16_t>(0xFFFF - index);
  return sample;
}

inline std::vector<hal::CanFrame> can_frames() {
  std::vector<hal::CanFrame> frames(4);
  frames[0].id = 0x123;
  frames[0].length = 8;
  for (std::uint8_t i = 0; i < 8; ++i) frames[0].data[i] = static_cast<std::uint8_t>(0xA0 + i);
  frames[0].received.ns = 1'700'000'000'000'000'001;
  frames[0].stamp_source = hal::StampSource::kKernel;
  frames[1].id = 0x18FF50E5;
  frames[1].extended = true;
  frames[1].length = 3;
  frames[1].data[0] = 0x00;
  frames[1].data[1] = 0xFF;
  frames[1].data[2] = 0x0F;
  frames[1].received.ns = 1'700'000'000'000'000'002;
  frames[1].stamp_source = hal::StampSource::kHardware;
  frames[1].adapter_time = hal::DeviceTime{59'999, 1000, 16};
  frames[2].id = 0x7FF;
  frames[2].fd = true;
  frames[2].length = 64;
  for (std::uint8_t i = 0; i < 64; ++i) frames[2].data[i] = static_cast<std::uint8_t>(i * 5);
  frames[2].received.ns = 1'700'000'000'000'000'003;
  frames[3].id = 0x001;
  frames[3].remote = true;
  frames[3].length = 4;  // a remote frame's DLC, without data
  frames[3].received.ns = 1'700'000'000'000'000'004;
  return frames;
}

}  // namespace ravon::mocks::testing
