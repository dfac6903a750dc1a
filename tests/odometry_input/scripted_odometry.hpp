#pragma once
// Scripted wheel odometry for the tests: a straight drive along x at a constant speed, sampled at 100 Hz on
// system time, and a source that plays a script of samples and errors.
#include <chrono>
#include <cstdint>
#include <deque>
#include <mutex>
#include <variant>

#include "hal/odometry.hpp"
#include "odometry_input/odometry_source.hpp"

namespace ravon::odometry_input::testing {

inline constexpr std::int64_t kPeriodNs = 10'000'000;
inline constexpr std::int64_t kStartNs = 1'000'000'000'000;
inline constexpr double kSpeed = 2.0;  // m/s

// The sample `k` periods after kStartNs, `offset_m` ahead on the line.
inline hal::OdometrySample line_sample(std::int64_t k, double offset_m = 0) {
  hal::OdometrySample s;
  const double t = static_cast<double>(k * kPeriodNs) * 1e-9;
  s.stamps.system = hal::SystemTime{kStartNs + k * kPeriodNs};
  s.sequence = static_cast<std::uint32_t>(k);
  s.pose = {offset_m + kSpeed * t, 0, 0};
  s.distance_m = offset_m + kSpeed * t;
  s.covariance = {1e-4 * s.distance_m, 0, 0, 0, 1e-5 * s.distance_m, 0, 0, 0, 1e-5 * s.distance_m};
  return s;
}

inline hal::SystemTime at_period(double k) {
  return hal::SystemTime{kStartNs + static_cast<std::int64_t>(k * static_cast<double>(kPeriodNs))};
}

class ScriptedSource final : public OdometrySource {
 public:
  using Step = std::variant<hal::OdometrySample, hal::Error>;
  void add(Step step) {
    std::scoped_lock lock(mutex_);
    script_.push_back(std::move(step));
  }
  hal::Result<hal::OdometrySample> next(std::chrono::milliseconds) override {
    std::scoped_lock lock(mutex_);
    if (script_.empty()) return hal::make_error(hal::ErrorCode::kEndOfStream, "script played");
    Step step = script_.front();
    script_.pop_front();
    if (auto* error = std::get_if<hal::Error>(&step)) return tl::unexpected(*error);
    return std::get<hal::OdometrySample>(step);
  }
  drivers::dds::TimeHealth time_health(hal::SystemTime now) const override {
    return {now, "scripted", true, 0, 0, 0, 0, 0, 0};
  }

 private:
  std::mutex mutex_;
  std::deque<Step> script_;
};

}  // namespace ravon::odometry_input::testing
