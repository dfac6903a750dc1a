#pragma once
// Collects what an OdometrySubscriber hands over (on its thread) for a test to wait on and inspect.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "drivers/dds/odometry_subscriber.hpp"

namespace ravon::dds_testing {

struct ReceivedOdometry {
  hal::OdometrySample sample;
  drivers::dds::OdometryReception reception;
};

class OdometryCollector {
 public:
  drivers::dds::OdometryHandlers handlers() {
    return {[this](const hal::OdometrySample& sample, const drivers::dds::OdometryReception& reception) {
              add([&] { samples_.push_back({sample, reception}); });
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

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<ReceivedOdometry> samples_;
  std::vector<drivers::dds::StreamGap> gaps_;
  std::vector<hal::Error> errors_;
};

}  // namespace ravon::dds_testing
