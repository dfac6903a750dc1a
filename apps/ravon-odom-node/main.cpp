// ravon-odom-node: publishes wheel odometry as nav_msgs/Odometry over Cyclone DDS (rt/odom by default),
// and the health of the clock that stamps it on /time_health, for the computers that run the visual
// odometry. Sources: a synthetic drive, an SLCAN adapter with the encoder DSP behind it, or a simulated
// DSP on a mock bus. Stops cleanly on SIGINT/SIGTERM.
#include <signal.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>

#include "drivers/can/slcan_bus.hpp"
#include "drivers/dds/host_clock.hpp"
#include "drivers/dds/keystore/secure_participant.hpp"
#include "drivers/dds/odometry_publisher.hpp"
#include "drivers/dds/vo_publisher.hpp"
#include "mock_dsp.hpp"
#include "odometry_input/can_source.hpp"
#include "sim_source.hpp"
#include "synthetic_source.hpp"

namespace {

using namespace ravon;
using drivers::dds::host_now;

struct Options {
  drivers::dds::OdometryPublisherConfig publisher;
  std::string time_health_topic{drivers::dds::kTimeHealthTopic};
  std::string source = "synthetic";
  odom_node::SyntheticDriveConfig drive;
  double rate_hz = 100;
  std::string slcan_device;
  std::uint32_t can_bitrate = 500'000;
  drivers::can::WheelGeometry geometry;
  timesync::ClockMapperConfig clock;
  double duration_s = 0;
  double wait_for_subscriber_s = 0;
  std::string dds_config;
  drivers::dds::keystore::SecuritySettings security;
  odom_node::SimSourceConfig sim;
};

bool stop_requested(const sigset_t& signals) {
  const timespec now{0, 0};
  return sigtimedwait(&signals, nullptr, &now) > 0;
}

// The source and, for mock-can, the simulated DSP that feeds it (declared after it, so it stops first).
struct Source {
  std::unique_ptr<odometry_input::OdometrySource> source;
  std::unique_ptr<odom_node::MockDsp> mock_dsp;
};

hal::Result<Source> make_source(const Options& options) {
  Source made;
  if (options.source == "synthetic") {
    made.source = std::make_unique<odom_node::SyntheticSource>(options.drive, options.rate_hz);
    return made;
  }
  if (options.source == "sim") {
    odom_node::SimSourceConfig sim = options.sim;
    sim.clock = options.clock;
    auto source = odom_node::SimSource::create(sim);
    if (!source) return tl::unexpected(source.error());
    made.source = std::move(*source);
    return made;
  }
  if (options.source == "slcan") {
    auto bus = std::make_unique<drivers::can::SlcanBus>(drivers::can::SlcanConfig{
        options.slcan_device, options.can_bitrate, true, std::chrono::milliseconds(500)});
    auto can = odometry_input::CanSource::create(std::move(bus), options.geometry, options.clock);
    if (!can) return tl::unexpected(can.error());
    made.source = std::move(*can);
    return made;
  }
  auto bus = std::make_unique<mocks::can::ScriptedCanBus>();
  mocks::can::ScriptedCanBus& bus_ref = *bus;
  auto can = odometry_input::CanSource::create(std::move(bus), options.geometry, options.clock);
  if (!can) return tl::unexpected(can.error());
  made.source = std::move(*can);
  made.mock_dsp =
      std::make_unique<odom_node::MockDsp>(bus_ref, options.geometry, options.drive, options.rate_hz);
  return made;
}

int run(const Options& options, const sigset_t& signals) {
  if (!options.dds_config.empty()) setenv("CYCLONEDDS_URI", ("file://" + options.dds_config).c_str(), 1);
  const drivers::dds::keystore::SecuritySettings security =
      drivers::dds::keystore::with_ros_environment(options.security);
  auto participant = drivers::dds::keystore::create_participant(security);
  if (!participant) {
    spdlog::error("cannot join the DDS domain: {}", participant.error().message);
    return 1;
  }
  drivers::dds::keystore::announce(security);
  auto publisher = drivers::dds::OdometryPublisher::create(*participant, options.publisher);
  if (!publisher) {
    spdlog::error("cannot publish odometry: {}", publisher.error().message);
    return 1;
  }
  auto health_publisher = drivers::dds::TimeHealthPublisher::create(*participant, options.time_health_topic);
  if (!health_publisher) {
    spdlog::error("cannot publish time health: {}", health_publisher.error().message);
    return 1;
  }
  auto source = make_source(options);
  if (!source) {
    spdlog::error("--source {}: {}", options.source, source.error().message);
    return 1;
  }
  spdlog::info("publishing wheel odometry from {} on rt{}", options.source, options.publisher.topic);

  if (options.wait_for_subscriber_s > 0) {
    const auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(options.wait_for_subscriber_s));
    if (auto matched = publisher->wait_for_subscribers(1, timeout); !matched) {
      spdlog::error("no subscriber within {} s: {}", options.wait_for_subscriber_s, matched.error().message);
      return 1;
    }
  }

  constexpr std::int64_t kHealthPeriodNs = 1'000'000'000;
  const hal::HostTime start = host_now();
  std::int64_t next_health_ns = start.ns;
  std::uint64_t published = 0;
  std::uint64_t failed = 0;
  int exit_code = 0;
  for (;;) {
    if (stop_requested(signals)) {
      spdlog::info("signal received, stopping");
      break;
    }
    const hal::HostTime now = host_now();
    if (options.duration_s > 0 && static_cast<double>(now.ns - start.ns) * 1e-9 > options.duration_s) break;
    if (now.ns >= next_health_ns) {
      next_health_ns += kHealthPeriodNs;
      if (auto sent = health_publisher->publish(source->source->time_health(hal::SystemTime{now.ns})); !sent)
        spdlog::warn("time health: {}", sent.error().message);
    }
    auto sample = source->source->next(std::chrono::milliseconds(100));
    if (!sample) {
      const hal::ErrorCode code = sample.error().code;
      if (code == hal::ErrorCode::kTimeout) continue;
      if (code == hal::ErrorCode::kInvalidData) {
        spdlog::warn("source: sample refused: {}", sample.error().message);
        continue;
      }
      if (code == hal::ErrorCode::kDisconnected) {
        spdlog::warn("source: {}; waiting for it to come back", sample.error().message);
        continue;
      }
      if (code != hal::ErrorCode::kEndOfStream) {
        spdlog::error("source: {}", sample.error().message);
        exit_code = 1;
      }
      break;
    }
    if (auto sent = publisher->publish(*sample); sent) {
      ++published;
    } else if (failed++ == 0) {
      spdlog::warn("publishing failed (further failures only counted): {}", sent.error().message);
    }
  }
  spdlog::info("published {} samples, {} failed", published, failed);
  return failed == 0 ? exit_code : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{
      "Publishes wheel odometry (nav_msgs/Odometry, reliable, keep-last) over Cyclone DDS with ROS 2 naming: "
      "topic /odom is the DDS topic rt/odom. Ctrl-C stops it."};
  app.add_option("--topic", options.publisher.topic, "ROS 2 topic name of the odometry")
      ->capture_default_str();
  app.add_option("--time-health-topic", options.time_health_topic, "ROS 2 topic name of the clock's health")
      ->capture_default_str();
  app.add_option("--frame", options.publisher.frames.frame, "header.frame_id")->capture_default_str();
  app.add_option("--child-frame", options.publisher.frames.child, "child_frame_id")->capture_default_str();
  app.add_option("--source", options.source,
                 "synthetic: a scripted drive; slcan: the encoder DSP behind an SLCAN adapter; mock-can: a "
                 "simulated DSP driving the scripted path on a mock bus, through the real decoder and "
                 "kinematics; sim: the "
                 "simulated world's encoder DSP (--scenario), stamped on the simulator's host clock")
      ->check(CLI::IsMember({"synthetic", "slcan", "mock-can", "sim"}))
      ->capture_default_str();
  auto* drive_group = app.add_option_group("drive", "the scripted drive (synthetic, mock-can)");
  std::string drive = "circle";
  double dsp_latency_us = 0;
  drive_group->add_option("--drive", drive, "line or circle")
      ->check(CLI::IsMember({"line", "circle"}))
      ->capture_default_str();
  drive_group->add_option("--speed", options.drive.speed_mps, "forward speed, m/s")->capture_default_str();
  drive_group->add_option("--yaw-rate", options.drive.yaw_rate_rps, "turn rate of the circle, rad/s")
      ->capture_default_str();
  drive_group->add_option("--rate", options.rate_hz, "samples per second")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  auto* sim_group = app.add_option_group("sim", "the simulated world's DSP (sim)");
  std::string scenario = "track20";
  sim_group->add_option("--scenario", scenario, "track20, loop, stop or slip")->capture_default_str();
  sim_group->add_option("--seed", options.sim.world.seed, "the simulated world's seed")
      ->capture_default_str();
  sim_group->add_option("--sim-speed", options.sim.speed, "playback rate against real time")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sim_group
      ->add_option("--sim-start", options.sim.start_s,
                   "true time (s) of the first sample played, as a node started (or restarted) late")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  auto* can_group = app.add_option_group("can", "the CAN bus and the vehicle (slcan, mock-can)");
  can_group->add_option("--slcan-device", options.slcan_device, "the SLCAN adapter's tty, e.g. /dev/ttyACM0");
  can_group->add_option("--can-bitrate", options.can_bitrate, "CAN bit rate")->capture_default_str();
  can_group->add_option("--wheel-radius", options.geometry.wheel_radius_m, "m")->capture_default_str();
  can_group->add_option("--ticks-per-revolution", options.geometry.ticks_per_revolution)
      ->capture_default_str();
  can_group->add_option("--wheelbase", options.geometry.wheelbase_m, "front to rear axle, m")
      ->capture_default_str();
  can_group->add_option("--track", options.geometry.track_m, "left to right wheel centre, m")
      ->capture_default_str();
  can_group
      ->add_option("--dsp-latency-us", dsp_latency_us,
                   "constant part of the DSP-to-host latency (calibrated), subtracted from the mapped time")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--duration", options.duration_s, "seconds to publish; 0: until Ctrl-C")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--wait-for-subscriber", options.wait_for_subscriber_s,
                 "seconds to wait for a subscriber before publishing; 0: do not wait")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--dds-config", options.dds_config,
                 "Cyclone DDS configuration file (sets CYCLONEDDS_URI), e.g. drivers/dds/config/loopback.xml")
      ->check(CLI::ExistingFile);
  app.add_option("--keystore", options.security.keystore,
                 "DDS Security: the SROS2 keystore (ravon-keystore makes one); default ROS_SECURITY_KEYSTORE")
      ->check(CLI::ExistingDirectory);
  app.add_option("--enclave", options.security.enclave,
                 "DDS Security: the enclave to join as, e.g. /ravon/odom_node; default ROS_SECURITY_ENCLAVE. "
                 "Without one, DDS runs unsecured");
  CLI11_PARSE(app, argc, argv);
  options.clock.transport_latency_ns = static_cast<std::int64_t>(dsp_latency_us * 1000);
  options.drive.shape = drive == "line" ? odom_node::DriveShape::kLine : odom_node::DriveShape::kCircle;
  options.geometry.effective_track_m = options.geometry.track_m;
  if (auto parsed = mocks::sim::scenario_from_name(scenario); parsed) {
    options.sim.world.scenario = *parsed;
  } else {
    spdlog::error("--scenario: {}", parsed.error().message);
    return 2;
  }

  const auto refuse = [](const std::string& why) {
    spdlog::error("{}", why);
    return 2;
  };
  if (auto valid = odom_node::validate(options.drive); !valid) return refuse(valid.error().message);
  if (auto name = drivers::dds::dds_topic_name(options.publisher.topic); !name)
    return refuse("--topic: " + name.error().message);
  if (options.source == "slcan" && options.slcan_device.empty())
    return refuse("--source slcan needs --slcan-device");
  if (options.source == "mock-can" && !(options.drive.speed_mps > 0))
    return refuse("--source mock-can drives forward only: --speed must be positive");
  // Blocked before any thread exists (Cyclone's included), so the signals reach only sigtimedwait.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return run(options, signals);
}
