// ravon-odom: prints the encoder DSP's decoded odometry live, from a SocketCAN interface, an SLCAN
// adapter or a recording (can0/data.csv). The bench tool that shows the DSP is alive.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>

#include "drivers/can/slcan_bus.hpp"
#include "drivers/can/socketcan_bus.hpp"
#include "mocks/can/playback_bus.hpp"
#include "odometry_monitor.hpp"

namespace {

using namespace ravon;
using namespace std::chrono_literals;

std::atomic<bool> g_stop{false};

hal::HostTime wall_now() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return {.ns = static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Print the encoder DSP's wheel odometry, decoded live from CAN (the DSP protocol is "
      "drivers/can/src/ravon_dsp.dbc)."};
  std::string interface, slcan_device, recording;
  std::uint32_t bitrate = 500'000;
  drivers::can::WheelGeometry geometry;
  drivers::can::DspDecoderConfig decoder;
  apps::odom::MonitorOptions monitor;
  std::uint64_t max_samples = 0;
  auto* source = app.add_option_group("source", "where the frames come from");
  source->add_option("--can", interface, "SocketCAN interface, e.g. can0");
  source->add_option("--slcan", slcan_device, "SLCAN adapter's tty, e.g. /dev/ttyACM0");
  source->add_option("--recording", recording, "a recording folder with can0/data.csv");
  source->require_option(1);
  app.add_option("--bitrate", bitrate, "SLCAN bit rate (10000 .. 1000000)")->capture_default_str();
  const std::map<std::string, drivers::can::SteeringMode> modes{
      {"4ws", drivers::can::SteeringMode::kFourWheelSteering},
      {"ackermann", drivers::can::SteeringMode::kAckermann},
      {"skid", drivers::can::SteeringMode::kSkidSteer}};
  app.add_option("--steering", geometry.mode, "steering mode: 4ws, ackermann or skid")
      ->transform(CLI::CheckedTransformer(modes, CLI::ignore_case))
      ->capture_default_str();
  app.add_option("--wheel-radius", geometry.wheel_radius_m, "m")->capture_default_str();
  app.add_option("--ticks-per-rev", geometry.ticks_per_revolution, "encoder ticks per wheel revolution")
      ->capture_default_str();
  app.add_option("--wheelbase", geometry.wheelbase_m, "front axle to rear axle, m")->capture_default_str();
  app.add_option("--track", geometry.track_m, "left to right wheel centres, m")->capture_default_str();
  app.add_option("--effective-track", geometry.effective_track_m, "skid-steer turning track, m")
      ->capture_default_str();
  app.add_option("--max-ticks-per-sample", decoder.max_ticks_per_sample,
                 "a larger step between two samples is refused as impossible")
      ->capture_default_str();
  app.add_option("--every", monitor.print_every, "print one pose of this many (0: health lines only)")
      ->capture_default_str();
  app.add_option("--samples", max_samples, "stop after this many samples (0: run until Ctrl-C)");
  CLI11_PARSE(app, argc, argv);

  auto odometry = drivers::can::WheelOdometry::create(geometry);
  if (!odometry) {
    spdlog::error("{}", odometry.error().message);
    return 2;
  }

  std::unique_ptr<hal::CanBus> bus;
  if (!interface.empty()) {
    drivers::can::SocketCanConfig config;
    config.interface = interface;
    config.filters = {{.id = drivers::can::dsp::kWheelTicksId, .mask = 0x7FC, .extended = false}};
    bus = std::make_unique<drivers::can::SocketCanBus>(config);
  } else if (!slcan_device.empty()) {
    bus = std::make_unique<drivers::can::SlcanBus>(
        drivers::can::SlcanConfig{.device = slcan_device, .bitrate = bitrate});
  } else {
    auto replay = mocks::can::recording_bus(recording);
    if (!replay) {
      spdlog::error("recording {}: {}", recording, replay.error().message);
      return 2;
    }
    bus = std::move(*replay);
  }
  if (auto started = bus->start(); !started) {
    spdlog::error("{}", started.error().message);
    return 1;
  }

  std::signal(SIGINT, [](int) { g_stop = true; });
  std::signal(SIGTERM, [](int) { g_stop = true; });
  apps::odom::OdometryMonitor printer(std::move(*odometry), decoder, monitor, stdout);
  int status = 0;
  while (!g_stop && (max_samples == 0 || printer.samples() < max_samples)) {
    const auto frame = bus->receive(200ms);
    if (frame) {
      printer.on_frame(*frame);
    } else if (frame.error().code == hal::ErrorCode::kEndOfStream) {
      break;
    } else if (frame.error().code != hal::ErrorCode::kTimeout) {
      spdlog::warn("{}", frame.error().message);  // the bus recovers by itself; keep reporting
    }
    if (printer.health_due(wall_now())) printer.print_health(*bus);
  }
  printer.print_health(*bus);
  bus->stop();
  if (printer.samples() == 0) {
    spdlog::error("no DSP sample decoded: is the DSP powered and on this bus?");
    status = 1;
  }
  return status;
}
