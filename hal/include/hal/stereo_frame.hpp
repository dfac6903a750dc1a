#pragma once
#include <cstdint>

#include "hal/image.hpp"
#include "hal/time.hpp"

namespace ravon::hal {

struct CameraFrame {
  Image image;
  Stamps stamps;
  std::uint64_t frame_id = 0;  // the camera's own frame counter (GigE Vision block id)
};

struct StereoFrame {
  CameraFrame left;
  CameraFrame right;
  std::uint64_t sequence = 0;  // consecutive pair number, assigned by whoever paired the two
};

}  // namespace ravon::hal
