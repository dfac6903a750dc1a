#pragma once
// A live rig in process for ravon-vo's fault tests: the simulated world's stereo pairs from a scripted
// hal::StereoCamera and its encoder DSP's odometry from a scripted OdometrySource, both paced in real time
// and stamped on this host's system clock, with faults on purpose:
//  - a camera gap (receive() times out for a span of the drive, as when both cameras vanish);
//  - a camera stall (the pairs of a span arrive together at its end, as a link that buffered them delivers
//    them late, each with its own device stamp);
//  - an odometry silence (the samples of a span never arrive);
//  - a system-clock step (from a moment on, every host and system stamp is off by a fixed amount, and the
//    ClockStepSignal is raised as SystemClockStepDetector would raise it).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include "drivers/can/wheel_odometry.hpp"
#include "hal/stereo_camera.hpp"
#include "mocks/can/sim_wheel_geometry.hpp"
#include "mocks/sim/world.hpp"
#include "odometry_input/odometry_source.hpp"
#include "timesync/clock_step_signal.hpp"
#include "timesync/system_clock.hpp"

namespace ravon::apps::testing {

struct Faults {
  std::int64_t camera_gap_from_ns = -1, camera_gap_to_ns = -1;      // true times
  std::int64_t camera_stall_from_ns = -1, camera_stall_to_ns = -1;  // true times
  std::int64_t odometry_gap_from_ns = -1, odometry_gap_to_ns = -1;  // true times
  std::int64_t clock_step_at_ns = -1;                               // true time
  std::int64_t clock_step_ns = 0;
  std::int64_t end_ns = 0;  // the camera ends the stream after this true time (0: the world's end)
};

// The shared time line: true time 0 is a moment on the steady clock and system_base_ns() on the system clock.
class Timeline {
 public:
  Timeline(const Faults& faults, timesync::ClockStepSignal* signal) : faults_(faults), signal_(signal) {}
  // True time 0 is 300 ms from now. Before any thread uses the time line.
  void begin() {
    start_ = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
    system_base_ns_ = timesync::system_now().ns + 300'000'000;
  }
  // Sleeps until true time t has come; false when `limit` came first.
  bool wait_until(std::int64_t true_ns, std::chrono::steady_clock::time_point limit) const {
    const auto due = start_ + std::chrono::nanoseconds(true_ns);
    std::this_thread::sleep_until(std::min(due, limit));
    return std::chrono::steady_clock::now() >= due;
  }
  // The system stamp of true time t, with the clock step after it happened.
  std::int64_t system_ns(std::int64_t true_ns) const {
    std::int64_t t = system_base_ns_ + true_ns;
    if (faults_.clock_step_at_ns >= 0 && true_ns >= faults_.clock_step_at_ns) {
      t += faults_.clock_step_ns;
      if (signal_ != nullptr && !raised_.exchange(true)) signal_->raise();
    }
    return t;
  }
  std::int64_t system_base_ns() const { return system_base_ns_; }
  const Faults& faults() const { return faults_; }

 private:
  Faults faults_;
  timesync::ClockStepSignal* signal_;
  std::chrono::steady_clock::time_point start_;
  std::int64_t system_base_ns_ = 0;
  mutable std::atomic<bool> raised_{false};
};

class ScriptedCamera final : public hal::StereoCamera {
 public:
  // The frames are rendered beforehand so that rendering does not slow the pacing.
  ScriptedCamera(mocks::sim::SimWorld& world, const Timeline& timeline) : timeline_(timeline) {
    const std::int64_t end = timeline.faults().end_ns;
    for (std::size_t i = 0; i < world.frame_count(); ++i) {
      if (end > 0 && world.frame_true_ns(i) > end) break;
      auto frame = world.next_frame();
      if (!frame) break;
      frames_.push_back({frame->stereo, frame->truth.true_ns, frame->truth.world_from_vehicle});
    }
  }
  hal::Status start() override { return {}; }
  void stop() override {}
  hal::Result<hal::StereoFrame> receive(std::chrono::milliseconds timeout) override {
    const Faults& f = timeline_.faults();
    const auto limit = std::chrono::steady_clock::now() + timeout;
    while (next_ < frames_.size()) {
      const std::int64_t t = frames_[next_].true_ns;
      const bool stalled = t >= f.camera_stall_from_ns && t < f.camera_stall_to_ns;
      const std::int64_t arrival = (stalled ? f.camera_stall_to_ns : t) + kLatencyNs;
      if (!timeline_.wait_until(arrival, limit)) {
        return hal::make_error(hal::ErrorCode::kTimeout, "scripted camera: no pair yet");
      }
      const Entry& entry = frames_[next_++];
      if (t >= f.camera_gap_from_ns && t < f.camera_gap_to_ns) continue;  // both cameras gone
      hal::StereoFrame pair = entry.stereo;
      for (hal::CameraFrame* side : {&pair.left, &pair.right}) {
        side->stamps.host_arrival.ns = timeline_.system_ns(arrival - kLatencyNs) + kLatencyNs;
        side->stamps.system.reset();
      }
      pair.sequence = sequence_++;
      delivered_true_ns_.push_back(t);
      delivered_truth_.push_back(entry.truth);
      ++statistics_.frames;
      return pair;
    }
    return hal::make_error(hal::ErrorCode::kEndOfStream, "scripted camera: the drive ended");
  }
  hal::CameraStatistics statistics() const override { return statistics_; }
  std::size_t frames() const { return frames_.size(); }
  // By pair sequence number, once the run is over.
  const std::vector<std::int64_t>& delivered_true_ns() const { return delivered_true_ns_; }
  const std::vector<Eigen::Isometry3d>& delivered_truth() const { return delivered_truth_; }

  static constexpr std::int64_t kLatencyNs = 4'000'000;  // the simulated camera link's latency

 private:
  struct Entry {
    hal::StereoFrame stereo;
    std::int64_t true_ns = 0;
    Eigen::Isometry3d truth;
  };
  const Timeline& timeline_;
  std::vector<Entry> frames_;
  std::size_t next_ = 0;
  std::uint64_t sequence_ = 0;
  hal::CameraStatistics statistics_;
  std::vector<std::int64_t> delivered_true_ns_;
  std::vector<Eigen::Isometry3d> delivered_truth_;
};

class ScriptedOdometry final : public odometry_input::OdometrySource {
 public:
  ScriptedOdometry(const mocks::sim::SimWorld& world, const Timeline& timeline)
      : samples_(world.wheels().samples()),
        true_ns_(world.wheels().true_ns()),
        timeline_(timeline),
        kinematics_(
            *drivers::can::WheelOdometry::create(mocks::can::wheel_geometry_of(world.config().wheels))) {}

  hal::Result<hal::OdometrySample> next(std::chrono::milliseconds timeout) override {
    const Faults& f = timeline_.faults();
    const auto limit = std::chrono::steady_clock::now() + timeout;
    while (next_ < samples_.size()) {
      const std::int64_t t = true_ns_[next_];
      if (!timeline_.wait_until(t, limit)) return hal::make_error(hal::ErrorCode::kTimeout, "no sample yet");
      hal::OdometrySample pose = kinematics_.update(samples_[next_++]);
      if (t >= f.odometry_gap_from_ns && t < f.odometry_gap_to_ns) continue;  // the DSP fell silent
      pose.stamps.system = hal::SystemTime{timeline_.system_ns(t)};
      return pose;
    }
    return hal::make_error(hal::ErrorCode::kEndOfStream, "the drive ended");
  }
  drivers::dds::TimeHealth time_health(hal::SystemTime now) const override {
    drivers::dds::TimeHealth health;
    health.stamp = now;
    health.clock = "dsp";
    health.ready = true;
    return health;
  }

 private:
  std::vector<hal::WheelSample> samples_;
  std::vector<std::int64_t> true_ns_;
  const Timeline& timeline_;
  drivers::can::WheelOdometry kinematics_;
  std::size_t next_ = 0;
};

}  // namespace ravon::apps::testing
