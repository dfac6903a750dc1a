#pragma once
// One stage thread of a pipeline: it takes items from its input queue until that is closed and drained,
// hands each to the stage's work, and closes its output when it ends, so the end of a stream travels down
// the pipeline and every stage finishes what it was given. The thread is joined on destruction.
#include <concepts>
#include <stop_token>
#include <string>
#include <thread>
#include <utility>

#include "pipeline/bounded_queue.hpp"

namespace ravon::pipeline {

class Stage {
 public:
  // `work` runs on the new thread: work(const std::stop_token&).
  template <typename Work>
  requires std::invocable<Work, std::stop_token> Stage(std::string name, Work&& work)
      : name_(std::move(name)), thread_(std::forward<Work>(work)) {}
  Stage(const Stage&) = delete;
  Stage& operator=(const Stage&) = delete;
  Stage(Stage&&) = default;
  Stage& operator=(Stage&&) = default;
  ~Stage() = default;  // std::jthread requests stop and joins

  void join() {
    if (thread_.joinable()) thread_.join();
  }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::jthread thread_;
};

}  // namespace ravon::pipeline
