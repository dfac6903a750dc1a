#pragma once
// A ring of time-stamped odometry poses, written by one thread and looked up by time from any number of
// others. The writer can be the CAN driver's thread or a subscriber to another computer's odometry: the
// history knows nothing about its writer.
//
// Memory ordering: one seqlock per slot, in the fence-free form (no std::atomic_thread_fence, which
// ThreadSanitizer does not model; see Boehm, "Can seqlocks get along with programming language memory
// models?", 2012):
//  - writer, sample n into slot n % capacity: sequence.store(2n+1, relaxed); each payload word
//    .store(release); sequence.store(2n+2, release); then published.store(n+1, release).
//  - reader of sample n: s1 = sequence.load(acquire), which must be 2n+2; each payload word .load(acquire);
//    s2 = sequence.load(relaxed). A word from a newer write carries (by its release/acquire pair) that
//    write's 2n'+1 into s2, so s2 != s1 exposes any mixed copy; only a copy with s2 == s1 is used, and
//    otherwise sample n counts as evicted.
// The payload lives in atomic words, so a torn read is detected and is never a data race. The writer never
// waits for a reader; a reader retries a bounded number of times and then answers "too old". On x86 the
// release stores and acquire loads are plain moves.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <type_traits>
#include <vector>

#include "hal/odometry.hpp"
#include "hal/result.hpp"

namespace ravon::timesync {

struct OdometryHistoryConfig {
  std::size_t capacity = 2048;            // samples kept (about 20 s of a 100 Hz DSP)
  std::int64_t max_gap_ns = 100'000'000;  // lookups between samples further apart than this fail
};

enum class LookupStatus {
  kPose,    // `sample` holds the pose at t
  kNotYet,  // t is newer than the newest sample (or the history is empty)
  kTooOld,  // the samples around t were evicted
  kGap,     // the samples around t are further apart than max_gap_ns
};

const char* to_string(LookupStatus status);

struct Lookup {
  LookupStatus status = LookupStatus::kNotYet;
  // kPose: interpolated on SE(2) (covariance and distance linearly), stamps.system = t; the raw stamps,
  // sequence and status are those of the nearer stored sample.
  hal::OdometrySample sample;
  std::int64_t nearest_sample_ns = 0;     // kPose: distance from t to the nearest stored sample
  std::optional<hal::SystemTime> newest;  // the newest stored sample's time, when there is one
};

class OdometryHistory {
 public:
  static hal::Result<std::unique_ptr<OdometryHistory>> create(const OdometryHistoryConfig& config);

  // Writer only. Samples are kept by stamps.system (the mapped time), which must be set and increase
  // strictly; a pose or covariance that is not finite is refused.
  hal::Status push(const hal::OdometrySample& sample);

  // Any thread, never blocks the writer.
  Lookup lookup(hal::SystemTime t) const;
  std::optional<hal::OdometrySample> newest() const;
  std::uint64_t pushed() const { return published_.load(std::memory_order_acquire); }
  const OdometryHistoryConfig& config() const { return config_; }

 private:
  static_assert(std::is_trivially_copyable_v<hal::OdometrySample>, "the payload is copied as raw words");
  static constexpr std::size_t kWords = (sizeof(hal::OdometrySample) + 7) / 8;
  struct alignas(64) Slot {
    std::atomic<std::uint64_t> sequence{0};
    std::array<std::atomic<std::uint64_t>, kWords> words{};
  };
  explicit OdometryHistory(const OdometryHistoryConfig& config);
  bool read(std::uint64_t index, hal::OdometrySample& out) const;
  static hal::SystemTime time_of(const hal::OdometrySample& s) {
    return s.stamps.system.value_or(hal::SystemTime{});
  }
  Lookup lookup_once(hal::SystemTime t, bool& torn) const;

  OdometryHistoryConfig config_;
  std::vector<Slot> slots_;
  std::atomic<std::uint64_t> published_{0};
  std::uint64_t written_ = 0;                 // writer-local
  std::optional<hal::SystemTime> last_time_;  // writer-local
};

}  // namespace ravon::timesync
