#pragma once
// One GigE Vision camera on the network, served by Aravis's fake GigE camera, sending one side of a
// FrameLibrary. Each camera needs an address of its own (see loopback_address.hpp).
#include <memory>
#include <string>

#include "fake_stereo/frame_library.hpp"
#include "hal/result.hpp"

namespace ravon::fake_stereo {

struct FakeCameraOptions {
  std::string address = "127.0.0.1";
  std::string serial;
  bool right = false;            // which image of each pair it sends
  double rate_hz = 0;            // the camera's initial frame rate; a driver may change it
  double lost_per_thousand = 0;  // GVSP packets dropped on purpose
};

// The frame period a camera starts with: `rate_hz`, or the source's own rate when it is 0; whole
// microseconds, as the camera's period register holds it.
std::int64_t initial_frame_period_ns(const FrameLibrary& library, double rate_hz);

class FakeCamera {
 public:
  static hal::Result<std::unique_ptr<FakeCamera>> start(const FrameLibrary& library,
                                                        FakeCameraOptions options);
  ~FakeCamera();
  FakeCamera(const FakeCamera&) = delete;
  FakeCamera& operator=(const FakeCamera&) = delete;

  const FakeCameraOptions& options() const { return options_; }

  struct Handle;  // what the fake camera's fill callback sees; defined in the source

 private:
  FakeCamera(const FrameLibrary& library, FakeCameraOptions options);
  const FrameLibrary& library_;
  FakeCameraOptions options_;
  std::unique_ptr<Handle> handle_;
};

}  // namespace ravon::fake_stereo
