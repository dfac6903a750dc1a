#include "timesync/odometry_history.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include "timesync/se2.hpp"

namespace ravon::timesync {

const char* to_string(LookupStatus status) {
  switch (status) {
    case LookupStatus::kPose:
      return "pose";
    case LookupStatus::kNotYet:
      return "not yet";
    case LookupStatus::kTooOld:
      return "too old";
    case LookupStatus::kGap:
      return "gap";
  }
  return "unknown";
}

hal::Result<std::unique_ptr<OdometryHistory>> OdometryHistory::create(const OdometryHistoryConfig& config) {
  if (config.capacity < 2) {
    return hal::make_error(hal::ErrorCode::kConfig, "odometry history: capacity must be at least 2, got " +
                                                        std::to_string(config.capacity));
  }
  if (config.max_gap_ns <= 0) {
    return hal::make_error(hal::ErrorCode::kConfig, "odometry history: max_gap_ns must be positive, got " +
                                                        std::to_string(config.max_gap_ns));
  }
  return std::unique_ptr<OdometryHistory>(new OdometryHistory(config));
}

OdometryHistory::OdometryHistory(const OdometryHistoryConfig& config)
    : config_(config), slots_(config.capacity) {}

hal::Status OdometryHistory::push(const hal::OdometrySample& sample) {
  if (!sample.stamps.system) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           "odometry history: sample " + std::to_string(sample.sequence) +
                               " has no system time (map its device time first)");
  }
  const hal::SystemTime time = *sample.stamps.system;
  if (last_time_ && time <= *last_time_) {
    return hal::make_error(hal::ErrorCode::kInvalidData, "odometry history: sample at " +
                                                             std::to_string(time.ns) +
                                                             " ns is not newer than the last one at " +
                                                             std::to_string(last_time_->ns) + " ns");
  }
  bool finite =
      std::isfinite(sample.pose.x) && std::isfinite(sample.pose.y) && std::isfinite(sample.pose.yaw);
  for (double c : sample.covariance) finite = finite && std::isfinite(c);
  if (!finite) {
    return hal::make_error(hal::ErrorCode::kInvalidData,
                           "odometry history: sample at " + std::to_string(time.ns) +
                               " ns has a pose or covariance that is not finite");
  }
  std::array<std::uint64_t, kWords> words{};
  std::memcpy(static_cast<void*>(words.data()), static_cast<const void*>(&sample), sizeof sample);
  const std::uint64_t index = written_;
  Slot& slot = slots_[index % slots_.size()];
  slot.sequence.store(2 * index + 1, std::memory_order_relaxed);
  for (std::size_t i = 0; i < kWords; ++i) slot.words[i].store(words[i], std::memory_order_release);
  slot.sequence.store(2 * index + 2, std::memory_order_release);
  written_ = index + 1;
  last_time_ = time;
  published_.store(written_, std::memory_order_release);
  return {};
}

bool OdometryHistory::read(std::uint64_t index, hal::OdometrySample& out) const {
  const Slot& slot = slots_[index % slots_.size()];
  const std::uint64_t before = slot.sequence.load(std::memory_order_acquire);
  if (before != 2 * index + 2) return false;
  std::array<std::uint64_t, kWords> words{};
  for (std::size_t i = 0; i < kWords; ++i) words[i] = slot.words[i].load(std::memory_order_acquire);
  if (slot.sequence.load(std::memory_order_relaxed) != before) return false;
  std::memcpy(static_cast<void*>(&out), static_cast<const void*>(words.data()), sizeof out);
  return true;
}

std::optional<hal::OdometrySample> OdometryHistory::newest() const {
  const std::uint64_t count = pushed();
  hal::OdometrySample sample;
  if (count == 0 || !read(count - 1, sample)) return std::nullopt;
  return sample;
}

Lookup OdometryHistory::lookup(hal::SystemTime t) const {
  constexpr int kAttempts = 4;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    bool torn = false;
    Lookup answer = lookup_once(t, torn);
    if (!torn) return answer;
  }
  Lookup answer;
  answer.status = LookupStatus::kTooOld;  // the writer kept overwriting the slots around t: t is at the edge
  return answer;
}

Lookup OdometryHistory::lookup_once(hal::SystemTime t, bool& torn) const {
  Lookup answer;
  const std::uint64_t count = pushed();
  if (count == 0) return answer;
  hal::OdometrySample newest;
  if (!read(count - 1, newest)) {
    torn = true;
    return answer;
  }
  answer.newest = time_of(newest);
  if (t > time_of(newest)) return answer;

  // Keep one slot of margin: the oldest slot is the next one the writer overwrites.
  const std::uint64_t capacity = slots_.size();
  std::uint64_t low = count > capacity - 1 ? count - (capacity - 1) : 0;
  hal::OdometrySample before;
  if (!read(low, before)) {
    torn = true;
    return answer;
  }
  if (t < time_of(before)) {
    answer.status = LookupStatus::kTooOld;
    return answer;
  }
  // Invariant: sample `low` is at or before t, sample `high` is after t (or is the newest, at t).
  std::uint64_t high = count - 1;
  hal::OdometrySample after = newest;
  while (high - low > 1) {
    const std::uint64_t middle = low + (high - low) / 2;
    hal::OdometrySample probe;
    if (!read(middle, probe)) {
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
    answer.sample = time_of(after) == t ? after : before;
    return answer;
  }
  if (time_of(after).ns - time_of(before).ns > config_.max_gap_ns) {
    answer.status = LookupStatus::kGap;
    return answer;
  }
  const double fraction = static_cast<double>(t.ns - time_of(before).ns) /
                          static_cast<double>(time_of(after).ns - time_of(before).ns);
  answer.status = LookupStatus::kPose;
  const std::int64_t to_before = t.ns - time_of(before).ns;
  const std::int64_t to_after = time_of(after).ns - t.ns;
  answer.sample = to_before <= to_after ? before : after;
  answer.sample.stamps.system = t;
  answer.sample.pose = interpolate(before.pose, after.pose, fraction);
  answer.sample.distance_m = (1.0 - fraction) * before.distance_m + fraction * after.distance_m;
  for (std::size_t i = 0; i < answer.sample.covariance.size(); ++i) {
    answer.sample.covariance[i] = (1.0 - fraction) * before.covariance[i] + fraction * after.covariance[i];
  }
  answer.nearest_sample_ns = std::min(to_before, to_after);
  return answer;
}

}  // namespace ravon::timesync
