#pragma once
// The simulated world as a hal::StereoCamera: frames in sequence, either paced in real time by their host
// arrival stamps or as fast as receive() is called, then kEndOfStream. receive() renders on the calling
// thread; start/stop/receive may be called from different threads.
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>

#include "hal/stereo_camera.hpp"
#include "mocks/sim/world.hpp"

namespace ravon::mocks::sim {

enum class Playback { kPaced, kAsFastAsRead };

class SimStereoCamera final : public hal::StereoCamera {
 public:
  SimStereoCamera(std::shared_ptr<SimWorld> world, Playback playback);

  hal::Status start() override;
  void stop() override;
  hal::Result<hal::StereoFrame> receive(std::chrono::milliseconds timeout) override;
  hal::CameraStatistics statistics() const override;

  // The ground truth of the frame receive() returned last (nullopt before the first).
  std::optional<GroundTruthFrame> last_truth() const;
  const SimWorld& world() const { return *world_; }

 private:
  std::shared_ptr<SimWorld> world_;
  Playback playback_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool running_ = false;
  std::chrono::steady_clock::time_point started_at_;
  std::int64_t first_arrival_ns_ = 0;
  std::optional<GroundTruthFrame> last_truth_;
  hal::CameraStatistics statistics_;
};

}  // namespace ravon::mocks::sim
