#pragma once
// A SeqlockRing of samples kept in the order of their mapped time (stamps.system), and the search for the
// two samples around a time that every history's lookup starts from. What a history interpolates between
// them is its own business. Sample: trivially copyable, with `hal::Stamps stamps` and `sequence`.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "hal/result.hpp"
#include "hal/time.hpp"
#include "timesync/lookup_status.hpp"
#include "timesync/seqlock_ring.hpp"

namespace ravon::timesync {

template <typename Sample>
struct Around {
  LookupStatus status = LookupStatus::kNotYet;
  // kPose: before <= t <= after, both the same sample when one lies at t. kGap: the two samples around t.
  // kNotYet with `newest` set: before is the newest sample.
  Sample before{};
  Sample after{};
  std::optional<hal::SystemTime> newest;  // the newest stored sample's time, when there is one
  // kPose: where t lies from before (0) to after (1), 0 when a sample lies at t; the nearer of the two
  // samples and its distance from t.
  double fraction = 0;
  Sample nearer{};
  std::int64_t nearest_ns = 0;
};

template <typename Sample>
class TimeOrderedRing {
 public:
  // `owner` names the history in messages ("odometry history").
  static hal::Status validate(std::size_t capacity, std::int64_t max_gap_ns, const char* owner) {
    if (capacity < 2) {
      return hal::make_error(
          hal::ErrorCode::kConfig,
          std::string(owner) + ": capacity must be at least 2, got " + std::to_string(capacity));
    }
    if (max_gap_ns <= 0) {
      return hal::make_error(
          hal::ErrorCode::kConfig,
          std::string(owner) + ": max_gap_ns must be positive, got " + std::to_string(max_gap_ns));
    }
    return {};
  }

  // capacity and max_gap_ns as validate() accepts them.
  TimeOrderedRing(std::size_t capacity, std::int64_t max_gap_ns, const char* owner)
      : ring_(capacity), max_gap_ns_(max_gap_ns), owner_(owner) {}

  // Writer only. stamps.system must be set and increase strictly; then `check_values(sample)` (a
  // hal::Status) has its say; only a sample that passes both is stored.
  template <typename CheckValues>
  hal::Status push(const Sample& sample, CheckValues&& check_values) {
    if (!sample.stamps.system) {
      return hal::make_error(hal::ErrorCode::kInvalidData,
                             std::string(owner_) + ": sample " + std::to_string(sample.sequence) +
                                 " has no system time (map its device time first)");
    }
    const hal::SystemTime time = *sample.stamps.system;
    if (last_time_ && time <= *last_time_) {
      return hal::make_error(hal::ErrorCode::kInvalidData, std::string(owner_) + ": sample at " +
                                                               std::to_string(time.ns) +
                                                               " ns is not newer than the last one at " +
                                                               std::to_string(last_time_->ns) + " ns");
    }
    if (hal::Status values = check_values(sample); !values) return values;
    ring_.push(sample);
    last_time_ = time;
    return {};
  }

  // Any thread, never blocks the writer: a search whose samples the writer keeps overwriting is retried a
  // bounded number of times and then answered kTooOld.
  Around<Sample> around(hal::SystemTime t) const {
    constexpr int kAttempts = 4;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      bool torn = false;
      Around<Sample> answer = around_once(t, torn);
      if (!torn) return answer;
    }
    Around<Sample> answer;
    answer.status =
        LookupStatus::kTooOld;  // the writer kept overwriting the slots around t: t is at the edge
    return answer;
  }

  std::optional<Sample> newest() const {
    const std::uint64_t count = pushed();
    Sample sample;
    if (count == 0 || !ring_.read(count - 1, sample)) return std::nullopt;
    return sample;
  }

  std::uint64_t pushed() const { return ring_.pushed(); }

 private:
  static hal::SystemTime time_of(const Sample& s) { return s.stamps.system.value_or(hal::SystemTime{}); }

  Around<Sample> around_once(hal::SystemTime t, bool& torn) const {
    Around<Sample> answer;
    const std::uint64_t count = pushed();
    if (count == 0) return answer;
    Sample newest;
    if (!ring_.read(count - 1, newest)) {
      torn = true;
      return answer;
    }
    answer.newest = time_of(newest);
    if (t > time_of(newest)) {
      answer.before = newest;
      return answer;
    }

    // Keep one slot of margin: the oldest slot is the next one the writer overwrites.
    const std::uint64_t capacity = ring_.capacity();
    std::uint64_t low = count > capacity - 1 ? count - (capacity - 1) : 0;
    Sample before;
    if (!ring_.read(low, before)) {
      torn = true;
      return answer;
    }
    if (t < time_of(before)) {
      answer.status = LookupStatus::kTooOld;
      return answer;
    }
    // Invariant: sample `low` is at or before t, sample `high` is after t (or is the newest, at t).
    std::uint64_t high = count - 1;
    Sample after = newest;
    while (high - low > 1) {
      const std::uint64_t middle = low + (high - low) / 2;
      Sample probe;
      if (!ring_.read(middle, probe)) {
        torn = true;
        return answer;
      }
      if (time_of(probe) <= t) {
        low = middle;
        before = probe;
      } else {
        high = middle;
        after = probe;
      }
    }
    if (time_of(after) == t || time_of(before) == t) {
      answer.status = LookupStatus::kPose;
      answer.before = answer.after = answer.nearer = time_of(after) == t ? after : before;
      return answer;
    }
    answer.before = before;
    answer.after = after;
    const std::int64_t to_before = t.ns - time_of(before).ns;
    const std::int64_t to_after = time_of(after).ns - t.ns;
    if (to_before + to_after > max_gap_ns_) {
      answer.status = LookupStatus::kGap;
      return answer;
    }
    answer.status = LookupStatus::kPose;
    answer.fraction = static_cast<double>(to_before) / static_cast<double>(to_before + to_after);
    answer.nearer = to_before <= to_after ? before : after;
    answer.nearest_ns = std::min(to_before, to_after);
    return answer;
  }

  SeqlockRing<Sample> ring_;
  std::int64_t max_gap_ns_;
  const char* owner_;
  std::optional<hal::SystemTime> last_time_;  // writer-local
};

}  // namespace ravon::timesync
