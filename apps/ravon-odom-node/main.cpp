// ravon-odom-node: publishes wheel odometry as nav_msgs/Odometry over Cyclone DDS (rt/odom by default),
// and the health of its clock on /time_health, for the computers that run the visual odometry.
// Source for now: a synthetic drive (a line or a circle at a rate). Stops cleanly on SIGINT/SIGTERM.
#include <signal.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <string>

#include "drivers/dds/host_clock.hpp"
#include "drivers/dds/odometry_publisher.hpp"
#include "drivers/dds/status_conversion.hpp"
#include "synthetic_drive.hpp"

namespace {

using namespace ravon;
using drivers::dds::host_now;

struct Options {
  drivers::dds::OdometryPublisherConfig publisher;
  odom_node::SyntheticDriveConfig drive;
  double rate_hz = 100;
  double duration_s = 0;
  double wait_for_subscriber_s = 0;
  std::string dds_config;
};

timespec to_timespec(std::int64_t ns) {
  return timespec{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

// Waits for `ns` or for a blocked SIGINT/SIGTERM, whichever comes first; true when a signal came.
bool signalled_within(const sigset_t& signals, std::int64_t ns) {
  if (ns <= 0) ns = 0;
  const timespec wait = to_timespec(ns);
  return sigtimedwait(&signals, nullptr, &wait) > 0;
}

int run(const Options& options, const sigset_t& signals) {
  if (!options.dds_config.empty()) setenv("CYCLONEDDS_URI", ("file://" + options.dds_config).c_str(), 1);
  auto participant = drivers::dds::Participant::create();
  if (!participant) {
    spdlog::error("cannot join the DDS domain: {}", participant.error().message);
    return 1;
  }
  auto publisher = drivers::dds::OdometryPublisher::create(*participant, options.publisher);
  if (!publisher) {
    spdlog::error("cannot publish odometry: {}", publisher.error().message);
    return 1;
  }
  auto health_name = drivers::dds::dds_topic_name(drivers::dds::kTimeHealthTopic);
  auto health_topic = drivers::dds::Topic<drivers::dds::TimeHealthMsg>::create(*participant, *health_name);
  if (!health_topic) {
    spdlog::error("cannot create the time-health topic: {}", health_topic.error().message);
    return 1;
  }
  auto health_writer = drivers::dds::Writer<drivers::dds::TimeHealthMsg>::create(
      *participant, *health_topic, drivers::dds::QosProfile::kStatus);
  if (!health_writer) {
    spdlog::error("cannot publish time health: {}", health_writer.error().message);
    return 1;
  }
  spdlog::info("publishing wheel odometry on rt{} at {} Hz (synthetic {} drive)", options.publisher.topic,
               options.rate_hz, options.drive.shape == odom_node::DriveShape::kLine ? "line" : "circle");

  if (options.wait_for_subscriber_s > 0) {
    const auto timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(options.wait_for_subscriber_s));
    if (auto matched = publisher->wait_for_subscribers(1, timeout); !matched) {
      spdlog::error("no subscriber within {} s: {}", options.wait_for_subscriber_s, matched.error().message);
      return 1;
    }
  }

  odom_node::SyntheticDrive drive(options.drive);
  const auto period_ns = static_cast<std::int64_t>(1e9 / options.rate_hz);
  const std::int64_t health_period_ns = 1'000'000'000;
  const auto duration_ns = static_cast<std::int64_t>(options.duration_s * 1e9);
  const hal::HostTime start = host_now();
  std::int64_t next_health_ns = 0;
  std::uint64_t published = 0;
  std::uint64_t failed = 0;
  for (std::int64_t k = 0;; ++k) {
    const std::int64_t due_ns = k * period_ns;
    if (duration_ns > 0 && due_ns > duration_ns) break;
    if (signalled_within(signals, start.ns + due_ns - host_now().ns)) {
      spdlog::info("signal received, stopping");
      break;
    }
    const hal::HostTime now = host_now();
    if (auto sent = publisher->publish(drive.sample(now.ns - start.ns, now)); sent) {
      ++published;
    } else if (failed++ == 0) {
      spdlog::warn("publishing failed (further failures only counted): {}", sent.error().message);
    }
    if (due_ns >= next_health_ns) {
      next_health_ns += health_period_ns;
      // The synthetic source samples on the host clock itself: its mapping is exact and always ready.
      drivers::dds::TimeHealth health{hal::SystemTime{now.ns}, "synthetic", true, 0, 0, published, 0, 0, 0};
      drivers::dds::TimeHealthMsg message{};
      drivers::dds::to_ros_time_health(health, message);
      if (auto sent = health_writer->write(message); !sent)
        spdlog::warn("time health: {}", sent.error().message);
    }
  }
  spdlog::info("published {} samples, {} failed", published, failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{
      "Publishes wheel odometry (nav_msgs/Odometry, best-effort) over Cyclone DDS, ROS 2 naming: "
      "topic /odom is the DDS topic rt/odom. Source: a synthetic drive. Ctrl-C stops it."};
  app.add_option("--topic", options.publisher.topic, "ROS 2 topic name of the odometry")
      ->capture_default_str();
  app.add_option("--frame", options.publisher.frames.frame, "header.frame_id")->capture_default_str();
  app.add_option("--child-frame", options.publisher.frames.child, "child_frame_id")->capture_default_str();
  app.add_option("--rate", options.rate_hz, "samples per second")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  std::string drive = "circle";
  app.add_option("--drive", drive, "synthetic drive: line or circle")
      ->check(CLI::IsMember({"line", "circle"}))
      ->capture_default_str();
  app.add_option("--speed", options.drive.speed_mps, "forward speed, m/s")->capture_default_str();
  app.add_option("--yaw-rate", options.drive.yaw_rate_rps, "turn rate of the circle, rad/s")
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
  CLI11_PARSE(app, argc, argv);
  options.drive.shape = drive == "line" ? odom_node::DriveShape::kLine : odom_node::DriveShape::kCircle;

  if (auto valid = odom_node::validate(options.drive); !valid) {
    spdlog::error("{}", valid.error().message);
    return 2;
  }
  if (auto name = drivers::dds::dds_topic_name(options.publisher.topic); !name) {
    spdlog::error("--topic: {}", name.error().message);
    return 2;
  }
  // Blocked before any thread exists (Cyclone's included), so the signals reach only sigtimedwait.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  return run(options, signals);
}
