#pragma once
#include <chrono>

#include "hal/result.hpp"
#include "hal/statistics.hpp"
#include "hal/stereo_frame.hpp"

namespace ravon::hal {

// A synchronised stereo pair, from hardware, a dataset, a recording or the simulated world.
class StereoCamera {
 public:
  virtual ~StereoCamera() = default;

  virtual Status start() = 0;
  virtual void stop() = 0;
  // The next pair, waiting at most `timeout`. Never throws.
  virtual Result<StereoFrame> receive(std::chrono::milliseconds timeout) = 0;
  virtual CameraStatistics statistics() const = 0;
};

}  // namespace ravon::hal
