#pragma once
// A head feed: one thread that writes every joint sample of the pan/tilt unit (HeadSource) into a
// timesync::HeadPoseHistory, as OdometryFeed does for the wheels. The VO side looks the history up by the
// exposure's mid-time (HeadExtrinsics); it never blocks the writer. A gap in the samples needs no record
// of its own here: the history refuses to interpolate across samples further apart than max_gap_ns.
//
// Threads: start() runs the writer thread; statistics(), time_health(), wait_for() and the history's
// lookups may be called from any thread. stop() or the destructor stops and joins it.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

#include "hal/head.hpp"
#include "hal/result.hpp"
#include "odometry_input/clock_health.hpp"
#include "odometry_input/head_source.hpp"
#include "timesync/head_pose_history.hpp"

namespace ravon::odometry_input {

struct HeadFeedConfig {
  timesync::HeadPoseHistoryConfig history;
};

// A finite source (a simulated drive) of `finite_samples` samples: a history that keeps all of them while
// the VO catches up. 0 (a live bus): the defaults.
HeadFeedConfig head_feed_config_of(std::size_t finite_samples);

struct HeadFeedStatistics {
  std::uint64_t samples = 0;        // written into the history
  std::uint64_t rejected = 0;       // refused by the source or by the history (stamp not increasing, ...)
  std::uint64_t source_errors = 0;  // timeouts not counted
  bool finished = false;            // a finite source ended (kEndOfStream) or failed for good
};

class HeadFeed {
 public:
  // Pulls `source` on the feed's thread.
  static hal::Result<std::unique_ptr<HeadFeed>> start(std::unique_ptr<HeadSource> source,
                                                      const HeadFeedConfig& config = {});
  ~HeadFeed();
  HeadFeed(const HeadFeed&) = delete;
  HeadFeed& operator=(const HeadFeed&) = delete;

  // Stops and joins the writer thread (idempotent); the history stays readable.
  void stop();

  const timesync::HeadPoseHistory& history() const { return *history_; }
  HeadFeedStatistics statistics() const;
  // The unit's clock mapping (clock "ptu") after its latest sample, stamped `now`; absent before the first.
  std::optional<drivers::dds::TimeHealth> time_health(hal::SystemTime now) const { return clock_.at(now); }
  // Waits until the history holds a sample at or after `t`, the feed ended, or `timeout` passed; returns
  // whether such a sample is there. For a frame whose head pose must be interpolated at `t`.
  bool wait_for(hal::SystemTime t, std::chrono::milliseconds timeout) const;

 private:
  HeadFeed(std::unique_ptr<timesync::HeadPoseHistory> history, std::unique_ptr<HeadSource> source);
  void run();
  void write(const hal::HeadJointSample& sample);  // writer thread only

  std::unique_ptr<timesync::HeadPoseHistory> history_;
  std::unique_ptr<HeadSource> source_;
  mutable std::mutex mutex_;  // guards statistics_; the history needs none
  mutable std::condition_variable pushed_;
  HeadFeedStatistics statistics_;
  ClockHealthSnapshot clock_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: it runs on the members above
};

}  // namespace ravon::odometry_input
