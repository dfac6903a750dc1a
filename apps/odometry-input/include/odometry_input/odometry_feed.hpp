#pragma once
// An odometry feed: one thread that writes every wheel-odometry sample into a timesync::OdometryHistory,
// from a local source (a CAN bus, a replay, the simulated DSP: OdometrySource) or from another computer over
// DDS (drivers::dds::OdometrySubscriber on e.g. rt/wheel/odom, as ravon-odom-node publishes it). The VO
// side looks the history up by frame time (PriorBuilder); it never blocks the writer.
//
// Gaps (a silence, lost samples, stamps that jumped or went back, a restarted node whose pose starts again
// at the identity) are recorded with the stamps around them, so that no prior is built across one even where
// the history could interpolate on both sides.
//
// Threads: start() runs the writer thread; statistics(), health(), time_health(), gap_between(), wait_for()
// and the history's lookups may be called from any thread. stop() or the destructor stops and joins it.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "drivers/dds/odometry_subscriber.hpp"
#include "drivers/dds/participant.hpp"
#include "hal/result.hpp"
#include "odometry_input/clock_health.hpp"
#include "odometry_input/odometry_source.hpp"
#include "timesync/odometry_history.hpp"

namespace ravon::odometry_input {

// One sample as it went into the history, for an observer (latency figures, a status line).
struct WrittenSample {
  const hal::OdometrySample& sample;
  hal::HostTime in_history;                // when the push returned
  std::optional<hal::SystemTime> written;  // DDS only: when the publisher wrote it (its source timestamp)
};

struct FeedConfig {
  timesync::OdometryHistoryConfig history;
  // health(): silent once no sample arrived for this long (host time).
  std::int64_t silent_after_ns = 500'000'000;
  // health(): a gap stays flagged this long after the stream resumed.
  std::int64_t gap_flag_hold_ns = 2'000'000'000;
  // Called on the writer thread after each sample went into the history; must not block.
  std::function<void(const WrittenSample&)> observer;
};

struct FeedStatistics {
  std::uint64_t samples = 0;   // written into the history
  std::uint64_t rejected = 0;  // refused by the source or by the history (stamp not increasing, not finite)
  std::uint64_t gaps = 0;      // gaps recorded (a silence that ends counts once)
  std::uint64_t lost_samples = 0;   // as DDS counted them
  std::uint64_t source_errors = 0;  // timeouts not counted
  bool finished = false;            // a finite source ended (kEndOfStream) or failed for good
};

enum class FeedState {
  kWaiting,  // no sample yet
  kOk,
  kSilent,  // nothing for longer than silent_after_ns
  kGap,     // a gap ended less than gap_flag_hold_ns ago (e.g. the odometry node restarted)
  kEnded,   // a finite source ended
};
const char* to_string(FeedState state);

// A span of system time with no usable odometry across it.
struct FeedGap {
  // The stamp of the last sample before it; where the stamps went back, the first stamp that did.
  hal::SystemTime last_before;
  std::optional<hal::SystemTime> first_after;  // of the first after it; absent while it lasts
  hal::HostTime detected_at;
  std::optional<hal::HostTime> resumed_at;  // when the first sample after it arrived
  // "silence", "samples lost", "stamp jump", "stamp went back", "writer changed", "disconnected", ...
  const char* cause = "";
};

struct FeedHealth {
  FeedState state = FeedState::kWaiting;
  std::int64_t since_last_sample_ns = 0;  // host time since the last sample arrived (kWaiting: since start)
  std::optional<FeedGap> last_gap;
};

class OdometryFeed {
 public:
  // Pulls `source` on the feed's thread.
  static hal::Result<std::unique_ptr<OdometryFeed>> start(std::unique_ptr<OdometrySource> source,
                                                          const FeedConfig& config);
  // Subscribes on `participant` (which must outlive the feed); the subscriber's thread is the writer.
  static hal::Result<std::unique_ptr<OdometryFeed>> subscribe(
      const drivers::dds::Participant& participant, const drivers::dds::OdometrySubscriberConfig& dds,
      const FeedConfig& config);
  ~OdometryFeed();
  OdometryFeed(const OdometryFeed&) = delete;
  OdometryFeed& operator=(const OdometryFeed&) = delete;

  // Stops and joins the writer thread (idempotent); the history stays readable.
  void stop();

  const timesync::OdometryHistory& history() const { return *history_; }
  FeedStatistics statistics() const;
  FeedHealth health(hal::HostTime now) const;
  // A local source's clock mapping (OdometrySource::time_health) after its latest sample, stamped `now`;
  // absent before the first and over DDS, where the publishing node reports its own clock.
  std::optional<drivers::dds::TimeHealth> time_health(hal::SystemTime now) const { return clock_.at(now); }
  // The first recorded gap that overlaps (from, to], if any.
  std::optional<FeedGap> gap_between(hal::SystemTime from, hal::SystemTime to) const;
  // Waits until the history holds a sample at or after `t`, the feed ended, or `timeout` passed; returns
  // whether such a sample is there. For pairing a frame with the odometry that covers it.
  bool wait_for(hal::SystemTime t, std::chrono::milliseconds timeout) const;
  // The DDS subscription (subscribe() only), e.g. to wait for the publisher.
  const drivers::dds::OdometrySubscriber* subscriber() const { return subscriber_.get(); }

 private:
  OdometryFeed(std::unique_ptr<timesync::OdometryHistory> history, const FeedConfig& config);
  void run_source();
  // Writer thread only.
  void write(const hal::OdometrySample& sample, std::optional<hal::SystemTime> written);
  void on_dds_gap(const drivers::dds::StreamGap& gap);
  void add_gap(FeedGap gap);  // with mutex_ held
  bool gap_open() const;      // the newest gap still lasts; with mutex_ held
  void finish();

  FeedConfig config_;
  std::unique_ptr<timesync::OdometryHistory> history_;
  hal::HostTime started_;
  std::optional<hal::SystemTime> last_stamp_;  // writer only
  bool find_stamp_jumps_ = true;               // local sources; the DDS subscriber finds its own

  mutable std::mutex
      mutex_;  // guards the gaps, the finished flag and the counters below; the history needs none
  mutable std::condition_variable pushed_;
  std::vector<FeedGap> gaps_;
  FeedStatistics statistics_;
  hal::HostTime last_arrival_;
  ClockHealthSnapshot clock_;

  std::unique_ptr<OdometrySource> source_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::unique_ptr<drivers::dds::OdometrySubscriber> subscriber_;  // last: its thread calls write()
};

}  // namespace ravon::odometry_input
