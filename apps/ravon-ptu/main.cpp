// ravon-ptu: the pan/tilt unit that carries the stereo head, on the bench: its state (joint angles, status,
// sample rate, refused samples, the last command's acknowledgement) and its commands (position, velocity,
// stop), over a rig's CAN bus, an SLCAN adapter or a SocketCAN interface (the protocol is
// drivers/can/src/ravon_ptu.dbc).
//
// Exit status: 0 done, 1 the unit or the bus failed (not heard, no acknowledgement, not reached), 2 bad
// arguments, 3 the unit refused the command.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <optional>

#include "ptu_bus.hpp"
#include "ptu_session.hpp"

namespace {

using namespace ravon;
namespace protocol = drivers::can::ptu;
using apps::ptu::kDegPerRad;

std::atomic<bool> g_stop{false};

std::chrono::milliseconds milliseconds(double seconds) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(seconds * 1000.0));
}

double seconds(std::chrono::nanoseconds duration) {
  return std::chrono::duration<double>(duration).count();
}

struct MoveOptions {
  std::optional<double> pan, tilt;  // degrees, or degrees per second; absent: hold (move) or 0 (velocity)
  bool wait_reached = false;
  double tolerance_deg = 0.1;
};

// Sends the command and reports its acknowledgement; with `move.wait_reached`, waits for the targets too.
int run_command(apps::ptu::PtuSession& session, protocol::CommandMode mode, const MoveOptions& move,
                double timeout_s) {
  const auto& latest = session.monitor().latest();
  double pan = move.pan.value_or(0), tilt = move.tilt.value_or(0);
  if (mode == protocol::CommandMode::kPosition) {
    pan = move.pan.value_or(latest->pan_rad * kDegPerRad);
    tilt = move.tilt.value_or(latest->tilt_rad * kDegPerRad);
  }
  const protocol::CommandFrame frame{
      .mode = mode, .pan = protocol::degrees_to_raw(pan), .tilt = protocol::degrees_to_raw(tilt)};
  auto ack = session.command(frame, milliseconds(timeout_s));
  if (!ack) {
    spdlog::error("{}", ack.error().message);
    return 1;
  }
  const char* what = mode == protocol::CommandMode::kPosition   ? "position"
                     : mode == protocol::CommandMode::kVelocity ? "velocity"
                                                                : "stop";
  const char* unit = mode == protocol::CommandMode::kVelocity ? "deg/s" : "deg";
  if (mode == protocol::CommandMode::kStop) {
    std::printf("command %u: stop: %s after %.3f s\n", ack->counter, apps::ptu::to_words(ack->result).c_str(),
                seconds(ack->after));
  } else {
    std::printf("command %u: %s pan %.2f %s, tilt %.2f %s: %s after %.3f s\n", ack->counter, what, pan, unit,
                tilt, unit, apps::ptu::to_words(ack->result).c_str(), seconds(ack->after));
  }
  std::fflush(stdout);
  if (ack->result != protocol::CommandResult::kAccepted) {
    spdlog::error("the pan/tilt unit refused command {}: {}", ack->counter, apps::ptu::to_words(ack->result));
    return 3;
  }
  if (move.wait_reached) {
    auto reached = session.wait_reached(pan, tilt, move.tolerance_deg, milliseconds(timeout_s));
    if (!reached) {
      spdlog::error("{}", reached.error().message);
      return 1;
    }
    const auto& now = session.monitor().latest();
    std::printf("reached pan %.2f deg, tilt %.2f deg in %.3f s\n", now->pan_rad * kDegPerRad,
                now->tilt_rad * kDegPerRad, seconds(*reached));
  }
  std::printf("%s\n", session.monitor().state_line().c_str());
  return 0;
}

int run_status(apps::ptu::PtuSession& session, bool watch, double period_s) {
  do {
    session.monitor().restart_rate();
    if (auto listened = session.listen(milliseconds(period_s)); !listened) {
      if (listened.error().code == hal::ErrorCode::kStopped) break;
      spdlog::error("{}", listened.error().message);
      return 1;
    }
    std::printf("%s\n", session.monitor().state_line().c_str());
    std::fflush(stdout);
  } while (watch && !g_stop);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Show the pan/tilt unit's state and command it over CAN (the protocol is "
      "drivers/can/src/ravon_ptu.dbc). "
      "The bus: --rig RIG.yaml (its can section), --device TTY (an SLCAN adapter, e.g. ravon-fake-stereo's "
      "--dsp-pty) or --interface IF (SocketCAN). Exit status: 0 done, 1 the unit or the bus failed, 2 bad "
      "arguments, 3 the unit refused the command."};
  apps::ptu::BusOptions bus_options;
  double listen_s = 2;
  double timeout_s = 5;
  app.add_option("--rig", bus_options.rig,
                 "a rig file whose can section is the unit's bus (slcan or socketcan)")
      ->check(CLI::ExistingFile);
  app.add_option("--device", bus_options.device, "an SLCAN adapter's tty, e.g. /dev/ttyACM0 or /dev/pts/N");
  app.add_option("--interface", bus_options.interface, "a SocketCAN interface, e.g. can0");
  app.add_option("--backend", bus_options.backend, "slcan (with --device) or socketcan (with --interface)")
      ->check(CLI::IsMember({"slcan", "socketcan"}));
  app.add_option("--bitrate", bus_options.bitrate, "SLCAN bit rate")->capture_default_str();
  app.add_option("--listen", listen_s, "seconds to wait for the unit's first sample")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--timeout", timeout_s,
                 "seconds to wait for a command's acknowledgement, and with --wait-reached for the targets")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  bool watch = false;
  double period_s = 1;
  auto* status =
      app.add_subcommand("status", "print the unit's state, over --period (with --watch: each period)");
  status->add_flag("--watch", watch, "print a line each period until Ctrl-C");
  status->add_option("--period", period_s, "seconds of samples per line")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  const auto range = CLI::Range(protocol::kMinDegrees, protocol::kMaxDegrees);
  MoveOptions move;
  auto* position = app.add_subcommand("move", "move both joints to angles (within the unit's limits)");
  position->add_option("--pan", move.pan, "pan angle, degrees (absent: the current one)")->check(range);
  position->add_option("--tilt", move.tilt, "tilt angle, degrees (absent: the current one)")->check(range);
  position->add_flag(
      "--wait-reached", move.wait_reached,
      "after the acknowledgement, wait until both joints are within --tolerance of the targets "
      "and print the time taken from the send");
  position->add_option("--tolerance", move.tolerance_deg, "degrees")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  MoveOptions rates;
  auto* velocity =
      app.add_subcommand("velocity", "turn both joints at rates until a limit or the next command");
  velocity->add_option("--pan", rates.pan, "pan rate, degrees per second (absent: 0)")->check(range);
  velocity->add_option("--tilt", rates.tilt, "tilt rate, degrees per second (absent: 0)")->check(range);
  auto* stop = app.add_subcommand("stop", "hold both joints where they are");
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }

  auto opened = apps::ptu::open_bus(bus_options);
  if (!opened) {
    spdlog::error("{}", opened.error().message);
    return 2;
  }
  if (auto started = opened->bus->start(); !started) {
    spdlog::error("{}", started.error().message);
    return 1;
  }
  std::signal(SIGINT, [](int) { g_stop = true; });
  std::signal(SIGTERM, [](int) { g_stop = true; });
  apps::ptu::PtuSession session(*opened->bus, opened->name, g_stop);
  int result = 1;
  if (auto heard = session.wait_for_unit(milliseconds(listen_s)); !heard) {
    spdlog::error("{}", heard.error().message);
  } else if (status->parsed()) {
    result = run_status(session, watch, period_s);
  } else if (position->parsed()) {
    result = run_command(session, protocol::CommandMode::kPosition, move, timeout_s);
  } else if (velocity->parsed()) {
    result = run_command(session, protocol::CommandMode::kVelocity, rates, timeout_s);
  } else if (stop->parsed()) {
    result = run_command(session, protocol::CommandMode::kStop, {}, timeout_s);
  }
  opened->bus->stop();
  return result;
}
