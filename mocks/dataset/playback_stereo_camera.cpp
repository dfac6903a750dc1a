#include "mocks/dataset/playback_stereo_camera.hpp"

#include <cmath>
#include <string>

namespace ravon::mocks::dataset {

PlaybackStereoCamera::PlaybackStereoCamera(StereoDataset dataset, PlaybackOptions options)
    : dataset_(std::move(dataset)), options_(options) {
  statistics_.drops = dataset_.unpaired.size();
}

hal::Status PlaybackStereoCamera::start() {
  if (options_.pacing == Pacing::kRealTime && !(std::isfinite(options_.speed) && options_.speed > 0)) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "playback speed " + std::to_string(options_.speed) + " must be a positive number");
  }
  std::lock_guard lock(mutex_);
  running_ = true;
  anchor_wall_ = Clock::now();
  anchor_stamp_ns_ = next_ < dataset_.pairs.size() ? dataset_.pairs[next_].left_stamps.host_arrival.ns : 0;
  return {};
}

void PlaybackStereoCamera::stop() {
  {
    std::lock_guard lock(mutex_);
    running_ = false;
  }
  wake_.notify_all();
}

PlaybackStereoCamera::Clock::time_point PlaybackStereoCamera::due_time(const PlaybackPair& pair) const {
  const double offset_ns =
      static_cast<double>(pair.left_stamps.host_arrival.ns - anchor_stamp_ns_) / options_.speed;
  return anchor_wall_ +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::nano>(offset_ns));
}

hal::Result<hal::StereoFrame> PlaybackStereoCamera::receive(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  if (!running_) return hal::make_error(hal::ErrorCode::kStopped, "playback is not started");
  if (next_ >= dataset_.pairs.size()) {
    return hal::make_error(hal::ErrorCode::kEndOfStream,
                           "end of " + dataset_.description + " after " + std::to_string(next_) + " pairs");
  }
  const PlaybackPair& pair = dataset_.pairs[next_];
  if (options_.pacing == Pacing::kRealTime) {
    const Clock::time_point due = due_time(pair);
    const Clock::time_point give_up = Clock::now() + timeout;
    const bool stopped = wake_.wait_until(lock, std::min(due, give_up), [this] { return !running_; });
    if (stopped) return hal::make_error(hal::ErrorCode::kStopped, "playback stopped while waiting");
    if (Clock::now() < due) return hal::make_error(hal::ErrorCode::kTimeout, "next pair is not due yet");
  }
  ++next_;
  lock.unlock();

  auto frame = load(pair);
  lock.lock();
  if (frame) {
    ++statistics_.frames;
  } else {
    ++statistics_.errors;
  }
  return frame;
}

hal::Result<hal::StereoFrame> PlaybackStereoCamera::load(const PlaybackPair& pair) {
  const auto& calibration = dataset_.calibration;
  auto left = reader_.read(pair.left_file, calibration.left.width, calibration.left.height);
  if (!left) return tl::unexpected(left.error());
  auto right = reader_.read(pair.right_file, calibration.right.width, calibration.right.height);
  if (!right) return tl::unexpected(right.error());
  hal::StereoFrame frame;
  frame.left = {std::move(*left), pair.left_stamps, pair.left_frame_id};
  frame.right = {std::move(*right), pair.right_stamps, pair.right_frame_id};
  frame.sequence = pair.sequence;
  return frame;
}

hal::CameraStatistics PlaybackStereoCamera::statistics() const {
  std::lock_guard lock(mutex_);
  return statistics_;
}

}  // namespace ravon::mocks::dataset
