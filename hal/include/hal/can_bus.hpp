#pragma once
#include <chrono>

#include "hal/can.hpp"
#include "hal/result.hpp"
#include "hal/statistics.hpp"

namespace ravon::hal {

class CanBus {
 public:
  virtual ~CanBus() = default;

  virtual Status start() = 0;
  virtual void stop() = 0;
  // The next frame, waiting at most `timeout`. Never throws.
  virtual Result<CanFrame> receive(std::chrono::milliseconds timeout) = 0;
  virtual Status send(const CanFrame& frame) = 0;
  virtual BusState state() const = 0;
  virtual CanStatistics statistics() const = 0;
};

}  // namespace ravon::hal
