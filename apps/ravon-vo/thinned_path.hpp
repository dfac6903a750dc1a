#pragma once
// The poses of a run for its top view, thinned as the run grows: every stride-th pose, the stride doubling
// whenever the path is full, so that its memory is bounded however long a live run lasts.
#include <cstddef>

#include "trajectory_metrics.hpp"

namespace ravon::apps {

class ThinnedPath {
 public:
  ThinnedPath() { poses_.reserve(kCapacity); }

  void add(const Eigen::Isometry3d& pose) {
    if (seen_++ % stride_ != 0) return;
    poses_.push_back(pose);
    if (poses_.size() < kCapacity) return;
    for (std::size_t i = 0; 2 * i < poses_.size(); ++i) poses_[i] = poses_[2 * i];
    poses_.resize((poses_.size() + 1) / 2);
    stride_ *= 2;
  }
  const eval::Trajectory& poses() const { return poses_; }

 private:
  static constexpr std::size_t kCapacity = 4096;
  std::size_t stride_ = 1;
  std::size_t seen_ = 0;
  eval::Trajectory poses_;
};

}  // namespace ravon::apps
