#pragma once
// The single slot between the VO's thread and the map's: the VO posts the latest map frame, the map thread
// takes it when it is free. Live, a frame posted before the last one was taken replaces it (latest wins)
// and is counted; lossless (a finite source), posting waits until the last one was taken. Both sides keep
// their buffers: posting copies into the slot's images, taking swaps them out.
#include <Eigen/Geometry>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <opencv2/core/mat.hpp>
#include <vector>

namespace ravon::apps {

struct MapRequest {
  std::uint64_t index = 0;  // the frame's PoseRecord::index
  std::int64_t t_ns = 0;
  cv::Mat left, right;  // rectified, Mono8
  Eigen::Isometry3d odom_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d odom_from_vehicle = Eigen::Isometry3d::Identity();
  std::vector<cv::Point2f> wrong_flow;
};

class MapMailbox {
 public:
  explicit MapMailbox(bool lossless) : lossless_(lossless) {}

  // Fills the slot through `fill(MapRequest&)`, under the lock; the slot's buffers are reused.
  template <typename Fill>
  void post(Fill&& fill) {
    {
      std::unique_lock lock(mutex_);
      if (lossless_) taken_.wait(lock, [this] { return !full_ || closed_; });
      if (full_) ++replaced_;
      fill(slot_);
      full_ = true;
    }
    ready_.notify_one();
  }

  // Waits for a frame and swaps it into `into`; false once closed with nothing left (the last frame posted
  // before close() is still handed out).
  bool take(MapRequest& into);
  void close();
  std::uint64_t replaced() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_, taken_;
  const bool lossless_;
  MapRequest slot_;
  bool full_ = false, closed_ = false;
  std::uint64_t replaced_ = 0;
};

}  // namespace ravon::apps
