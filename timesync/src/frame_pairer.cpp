#include "timesync/frame_pairer.hpp"

#include <chrono>
#include <thread>

namespace ravon::timesync {
namespace {

std::uint32_t bit(PairingFlag flag) {
  return static_cast<std::uint32_t>(flag);
}

std::uint32_t failure_flag(LookupStatus status) {
  switch (status) {
    case LookupStatus::kGap:
      return bit(PairingFlag::kGap);
    case LookupStatus::kTooOld:
      return bit(PairingFlag::kTooOld);
    case LookupStatus::kNotYet:
      return bit(PairingFlag::kMissing);
    case LookupStatus::kPose:
      return 0;
  }
  return 0;
}

}  // namespace

FramePairer::FramePairer(const OdometryHistory& history, const FramePairerConfig& config)
    : history_(history), config_(config) {}

PairingResult FramePairer::poll(hal::SystemTime frame_time, hal::SystemTime now) {
  if (pending_frame_ && *pending_frame_ != frame_time) pending_frame_.reset();  // the caller moved on
  PairingResult result;
  if (pending_frame_) result.flags |= bit(PairingFlag::kLate);

  const Lookup current = history_.lookup(frame_time);
  if (current.status == LookupStatus::kNotYet && now.ns < frame_time.ns + config_.max_wait_ns) {
    pending_frame_ = frame_time;
    result.status = PairingStatus::kPending;
    return result;
  }
  pending_frame_.reset();
  if (current.status != LookupStatus::kPose) {
    result.status = PairingStatus::kVisionOnly;
    result.flags = (result.flags & ~bit(PairingFlag::kLate)) | failure_flag(current.status);
    return resolve(result, frame_time, std::nullopt);
  }

  OdometryDelta& delta = result.delta;
  delta.current_time = frame_time;
  delta.current = current.sample.pose;
  delta.odometry_age_ns = current.nearest_sample_ns;
  std::optional<hal::OdometrySample> previous;
  if (previous_frame_) {
    const Lookup fresh = history_.lookup(*previous_frame_);
    if (fresh.status == LookupStatus::kPose) {
      previous = fresh.sample;
    } else if (previous_pose_) {
      previous = previous_pose_;
      result.flags |= bit(PairingFlag::kPreviousCached);
    } else {
      result.status = PairingStatus::kVisionOnly;
      result.flags |= failure_flag(fresh.status);
      return resolve(result, frame_time, current.sample);
    }
  }
  if (previous) {
    delta.previous_time = previous->stamps.system.value_or(frame_time);
    delta.previous = previous->pose;
    delta.delta = between(previous->pose, current.sample.pose);
    delta.delta_covariance = between_covariance(previous->pose, previous->covariance, current.sample.pose,
                                                current.sample.covariance);
  } else {
    result.flags |= bit(PairingFlag::kFirstFrame);
    delta.previous_time = frame_time;
    delta.previous = current.sample.pose;
  }
  result.status = PairingStatus::kPaired;
  return resolve(result, frame_time, current.sample);
}

PairingResult FramePairer::resolve(PairingResult result, hal::SystemTime frame_time,
                                   std::optional<hal::OdometrySample> pose) {
  previous_frame_ = frame_time;
  previous_pose_ = pose;
  statistics_.frames.fetch_add(1, std::memory_order_relaxed);
  if (result.status == PairingStatus::kPaired) statistics_.paired.fetch_add(1, std::memory_order_relaxed);
  if (result.has(PairingFlag::kLate)) statistics_.late.fetch_add(1, std::memory_order_relaxed);
  if (result.has(PairingFlag::kMissing)) statistics_.missing.fetch_add(1, std::memory_order_relaxed);
  if (result.has(PairingFlag::kGap)) statistics_.gap.fetch_add(1, std::memory_order_relaxed);
  if (result.has(PairingFlag::kTooOld)) statistics_.too_old.fetch_add(1, std::memory_order_relaxed);
  return result;
}

PairingResult FramePairer::wait(hal::SystemTime frame_time) {
  for (;;) {
    PairingResult result = poll(frame_time, system_now());
    if (result.status != PairingStatus::kPending) return result;
    std::this_thread::sleep_for(std::chrono::nanoseconds(config_.poll_interval_ns));
  }
}

}  // namespace ravon::timesync
