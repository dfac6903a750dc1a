#pragma once
// A pipeline run's poses, in order: optionally slow (an output stage that falls behind) and passing each
// pose on to another sink.
#include <chrono>
#include <thread>
#include <vector>

#include "pipeline_run.hpp"

namespace ravon::apps::testing {

class PoseCollector final : public PoseSink {
 public:
  explicit PoseCollector(std::chrono::milliseconds delay = {}, PoseSink* also = nullptr)
      : delay_(delay), also_(also) {}
  void on_pose(const PoseRecord& record) override {
    if (delay_.count() > 0) std::this_thread::sleep_for(delay_);
    records.push_back(record);
    if (also_ != nullptr) also_->on_pose(record);
  }
  std::vector<PoseRecord> records;

 private:
  std::chrono::milliseconds delay_;
  PoseSink* also_;
};

}  // namespace ravon::apps::testing
