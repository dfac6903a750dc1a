#pragma once
// The poses of a run for its top view, thinned as the run grows: every stride-th pose, the stride doubling
// whenever the path is full, so that its memory is bounded however long a live run lasts.
#include <cstddef>
#include <span>

#include "trajectory_metrics.hpp"

namespace ravon::apps {

class ThinnedPath {
 public:
  // The storage is allocated and written once here, so that the resident memory does not creep up as the
  // path fills.
  ThinnedPath() : poses_(kCapacity, Eigen::Isometry3d::Identity()) {}

  void add(const Eigen::Isometry3d& pose) {
    if (seen_++ % stride_ != 0) return;
    poses_[size_++] = pose;
    if (size_ < kCapacity) return;
    for (std::size_t i = 0; 2 * i < size_; ++i) poses_[i] = poses_[2 * i];
    size_ = (size_ + 1) / 2;
    stride_ *= 2;
  }
  eval::Trajectory poses() const { return {view().begin(), view().end()}; }
  std::span<const Eigen::Isometry3d> view() const { return {poses_.data(), size_}; }

 private:
  static constexpr std::size_t kCapacity = 4096;
  std::size_t stride_ = 1;
  std::size_t seen_ = 0;
  std::size_t size_ = 0;
  eval::Trajectory poses_;
};

}  // namespace ravon::apps
