#pragma once
// A hal::StereoCamera that plays a StereoDataset (KITTI, EuRoC, a ravon recording).
//
// - Pacing::kAsFastAsRead: each receive() returns the next pair at once.
// - Pacing::kRealTime: pair i is released when the wall clock has advanced (stamp_i - stamp_first) / speed
//   since start() (left host-arrival stamps); receive() returns kTimeout when the next pair is not due within
//   the timeout. Stamps are always the data's own (device and host arrival), paced or not.
// - The end gives kEndOfStream; before start() or after stop() receive() gives kStopped (stop() wakes a
//   waiting receive()). start() after stop() resumes at the next pair.
// - A missing or corrupt image fails that receive() with the error naming the file (kIo / kInvalidData),
//   counts in statistics().errors, and playback goes on with the next pair.
// - statistics().drops counts the dataset's unpaired images.
// receive() is for one consumer thread; stop() and statistics() may be called from any thread.
#include <chrono>
#include <condition_variable>
#include <mutex>

#include "hal/stereo_camera.hpp"
#include "mocks/dataset/image_files.hpp"
#include "mocks/dataset/stereo_dataset.hpp"

namespace ravon::mocks::dataset {

enum class Pacing { kAsFastAsRead, kRealTime };

struct PlaybackOptions {
  Pacing pacing = Pacing::kAsFastAsRead;
  double speed = 1.0;  // for kRealTime: 2.0 plays twice as fast as recorded
};

class PlaybackStereoCamera final : public hal::StereoCamera {
 public:
  explicit PlaybackStereoCamera(StereoDataset dataset, PlaybackOptions options = {});

  hal::Status start() override;
  void stop() override;
  hal::Result<hal::StereoFrame> receive(std::chrono::milliseconds timeout) override;
  hal::CameraStatistics statistics() const override;

  const StereoDataset& dataset() const { return dataset_; }

 private:
  using Clock = std::chrono::steady_clock;

  Clock::time_point due_time(const PlaybackPair& pair) const;
  hal::Result<hal::StereoFrame> load(const PlaybackPair& pair);

  const StereoDataset dataset_;
  const PlaybackOptions options_;
  ImageFileReader reader_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool running_ = false;
  std::size_t next_ = 0;
  Clock::time_point anchor_wall_;
  std::int64_t anchor_stamp_ns_ = 0;
  hal::CameraStatistics statistics_;
};

}  // namespace ravon::mocks::dataset
