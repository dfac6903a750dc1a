#include "mocks/sim/stereo_camera.hpp"

namespace ravon::mocks::sim {

SimStereoCamera::SimStereoCamera(std::shared_ptr<SimWorld> world, Playback playback)
    : world_(std::move(world)), playback_(playback) {}

hal::Status SimStereoCamera::start() {
  std::lock_guard lock(mutex_);
  if (running_) return {};
  running_ = true;
  // Paced playback keeps the stamps' spacing from here on (also after a stop/start pause).
  started_at_ = std::chrono::steady_clock::now();
  const std::size_t next = world_->next_index();
  first_arrival_ns_ = next < world_->frame_count() ? world_->frame_stamps(next).host_arrival.ns : 0;
  return {};
}

void SimStereoCamera::stop() {
  {
    std::lock_guard lock(mutex_);
    running_ = false;
  }
  wake_.notify_all();
}

hal::Result<hal::StereoFrame> SimStereoCamera::receive(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  if (!running_) return hal::make_error(hal::ErrorCode::kStopped, "sim camera: not started");
  const std::size_t next = world_->next_index();
  if (playback_ == Playback::kPaced && next < world_->frame_count()) {
    const auto due = started_at_ +
                     std::chrono::nanoseconds(world_->frame_stamps(next).host_arrival.ns - first_arrival_ns_);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    if (wake_.wait_until(lock, std::min(due, deadline), [this] { return !running_; }))
      return hal::make_error(hal::ErrorCode::kStopped, "sim camera: stopped while waiting");
    if (std::chrono::steady_clock::now() < due)
      return hal::make_error(hal::ErrorCode::kTimeout, "sim camera: no frame yet");
  }
  auto frame = world_->next_frame();
  if (!frame) {
    if (frame.error().code != hal::ErrorCode::kEndOfStream) ++statistics_.errors;
    return tl::unexpected(frame.error());
  }
  ++statistics_.frames;
  last_truth_ = std::move(frame->truth);
  return std::move(frame->stereo);
}

hal::CameraStatistics SimStereoCamera::statistics() const {
  std::lock_guard lock(mutex_);
  return statistics_;
}

std::optional<GroundTruthFrame> SimStereoCamera::last_truth() const {
  std::lock_guard lock(mutex_);
  return last_truth_;
}

}  // namespace ravon::mocks::sim
