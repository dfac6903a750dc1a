#pragma once
// A simulated encoder DSP for ravon-odom-node --source mock-can: a thread that drives the synthetic
// path in real time and puts the wheel samples that a four-wheel-steered vehicle would measure on a
// scripted CAN bus, as the DSP's three frames each (mocks::can::DspEmitter).
#include <atomic>
#include <thread>

#include "drivers/can/wheel_geometry.hpp"
#include "mocks/can/scripted_can_bus.hpp"
#include "synthetic_drive.hpp"

namespace ravon::odom_node {

class MockDsp {
 public:
  // `bus` must outlive the MockDsp.
  MockDsp(mocks::can::ScriptedCanBus& bus, const drivers::can::WheelGeometry& geometry,
          const SyntheticDriveConfig& drive, double rate_hz);
  ~MockDsp();
  MockDsp(const MockDsp&) = delete;
  MockDsp& operator=(const MockDsp&) = delete;

 private:
  void run();

  mocks::can::ScriptedCanBus& bus_;
  drivers::can::WheelGeometry geometry_;
  SyntheticDriveConfig drive_;
  double rate_hz_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: started once the rest exists
};

}  // namespace ravon::odom_node
