#pragma once
// Collects what an OdometrySubscriber hands over (on its thread) for a test to wait on and inspect; with
// a history, it first writes each sample into it, as an application does.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "drivers/dds/host_clock.hpp"
#include "drivers/dds/odometry_subscriber.hpp"
#include "timesync/odometry_history.hpp"

namespace ravon::dds_testing {

struct ReceivedOdometry {
  hal::OdometrySample sample;
  drivers::dds::OdometryReception reception;
  hal::HostTime in_history;  // when the history push returned (with a history)
  hal::Status pushed;
};

class OdometryCollector {
 public:
  OdometryCollector() = default;
  // `history` must outlive the subscriber that calls the handlers.
  explicit OdometryCollector(timesync::OdometryHistory& history) : history_(&history) {}

  drivers::dds::OdometryHandlers handlers() {
    return {[this](const hal::OdometrySample& sample, const drivers::dds::OdometryReception& reception) {
              hal::Status pushed;
              if (history_ != nullptr) pushed = history_->push(sample);
              const hal::HostTime in_history = drivers::dds::host_now();
              add([&] { samples_.push_back({sample, reception, in_history, pushed}); });
            },
            [this](const drivers::dds::StreamGap& gap) { add([&] { gaps_.push_back(gap); }); },
            [this](const hal::Error& error) { add([&] { errors_.push_back(error); }); }};
  }

  // Waits until `done(samples, gaps)` holds or `timeout` passed; returns whether it holds.
  template <typename Done>
  bool wait_for(Done done, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return done(samples_, gaps_); });
  }
  std::size_t sample_count() const {
    std::scoped_lock lock(mutex_);
    return samples_.size();
  }
  std::vector<ReceivedOdometry> samples() const {
    std::scoped_lock lock(mutex_);
    return samples_;
  }
  std::vector<drivers::dds::StreamGap> gaps() const {
    std::scoped_lock lock(mutex_);
    return gaps_;
  }
  std::vector<hal::Error> errors() const {
    std::scoped_lock lock(mutex_);
    return errors_;
  }

 private:
  template <typename Change>
  void add(Change change) {
    {
      std::scoped_lock lock(mutex_);
      change();
    }
    changed_.notify_all();
  }

  timesync::OdometryHistory* history_ = nullptr;  // written by the subscriber's thread only
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<ReceivedOdometry> samples_;
  std::vector<drivers::dds::StreamGap> gaps_;
  std::vector<hal::Error> errors_;
};

}  // namespace ravon::dds_testing
