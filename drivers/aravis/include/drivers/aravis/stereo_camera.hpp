#pragma once
// A GigE Vision or USB3 Vision stereo pair, driven by Aravis, as a hal::StereoCamera.
//  - open(): finds both cameras (by serial, device id or address), applies and reads back their
//    configuration; any refused value is an error naming the camera, the setting and the value.
//  - start(): one streaming thread per camera pops its buffers and wraps each, without copying, into a
//    hal::Image that re-queues the buffer when the last copy goes; a pairing thread of the driver's own
//    pairs them by time stamp. A camera that vanishes is reconnected with backoff on its own thread.
//  - receive(): the next pair. Device and host-arrival stamps are Aravis's, untouched.
#include <chrono>
#include <memory>

#include "drivers/aravis/rig_config.hpp"
#include "drivers/aravis/statistics.hpp"
#include "hal/stereo_camera.hpp"

namespace ravon::aravis {

class AravisStereoCamera final : public hal::StereoCamera {
 public:
  static hal::Result<std::unique_ptr<AravisStereoCamera>> open(const StereoRigConfig& config);
  ~AravisStereoCamera() override;

  hal::Status start() override;
  void stop() override;
  hal::Result<hal::StereoFrame> receive(std::chrono::milliseconds timeout) override;
  hal::CameraStatistics statistics() const override;

  RigStatistics rig_statistics() const;
  ConnectionState state(Side side) const;

 private:
  class Impl;
  explicit AravisStereoCamera(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ravon::aravis
