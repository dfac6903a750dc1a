#include "odometry_monitor.hpp"

#include <cmath>

namespace ravon::apps::odom {

OdometryMonitor::OdometryMonitor(drivers::can::WheelOdometry odometry, drivers::can::DspDecoderConfig decoder,
                                 MonitorOptions options, std::FILE* out)
    : decoder_(decoder), odometry_(std::move(odometry)), options_(options), out_(out) {
  std::fprintf(out_,
               "# seq dsp_time_us host_time_ns x_m y_m yaw_rad sigma_xy_m sigma_yaw_rad distance_m status\n");
}

void OdometryMonitor::on_frame(const hal::CanFrame& frame) {
  const auto result = decoder_.push(frame);
  if (!result.sample) return;
  const auto pose = odometry_.update(*result.sample);
  if (options_.print_every == 0 || (decoder_.statistics().samples - 1) % options_.print_every != 0) return;
  const auto& c = pose.covariance;
  std::fprintf(out_, "%u %llu %lld %.4f %.4f %.5f %.4f %.5f %.3f 0x%04x\n", pose.sequence,
               static_cast<unsigned long long>(pose.stamps.device.ticks),
               static_cast<long long>(pose.stamps.host_arrival.ns), pose.pose.x, pose.pose.y, pose.pose.yaw,
               std::sqrt(c[0] + c[4]), std::sqrt(c[8]), pose.distance_m, pose.status);
}

void OdometryMonitor::print_health(const hal::CanBus& bus) {
  const auto& s = decoder_.statistics();
  const auto bus_statistics = bus.statistics();
  std::fprintf(
      out_,
      "# health: bus %s, frames %llu, bus drops %llu, bus errors %llu | dsp frames %llu, samples %llu, "
      "missed %llu, resyncs %llu, restarts %llu, tick wraps %llu, time wraps %llu, rejected",
      hal::to_string(bus.state()), static_cast<unsigned long long>(bus_statistics.frames),
      static_cast<unsigned long long>(bus_statistics.drops),
      static_cast<unsigned long long>(bus_statistics.errors), static_cast<unsigned long long>(s.frames),
      static_cast<unsigned long long>(s.samples), static_cast<unsigned long long>(s.missed_samples),
      static_cast<unsigned long long>(s.resyncs), static_cast<unsigned long long>(s.restarts),
      static_cast<unsigned long long>(s.tick_wraps), static_cast<unsigned long long>(s.time_wraps));
  for (std::size_t reason = 0; reason < drivers::can::dsp::kRejectionCount; ++reason) {
    std::fprintf(out_, " %s=%llu",
                 drivers::can::dsp::to_string(static_cast<drivers::can::dsp::Rejection>(reason)),
                 static_cast<unsigned long long>(s.rejected[reason]));
  }
  std::fprintf(out_, "\n");
  std::fflush(out_);
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  last_health_ns_ = static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

}  // namespace ravon::apps::odom
