// ravon-fake-stereo: the bench's camera pair. Two GigE Vision cameras (Aravis's fake GigE camera), one
// per address, sending the images of a dataset folder (KITTI or ASL layout), a ravon recording, the
// simulated world or synthetic pairs, stamped with the source's own times. With --dsp-pty it also serves the
// simulated world's encoder DSP and pan/tilt unit on an SLCAN adapter emulated on a pty, in step with the
// images; the unit takes the host's commands there.
//
// Loopback (the bench and the tests): each camera needs an address of its own on an interface. By default
// the left one is 127.0.0.1 and the right one 127.0.0.2; the program adds 127.0.0.2 to lo when it runs as
// root (`ip addr add 127.0.0.2/8 dev lo`), or says what to run. A driver receiving on loopback must disable
// the packet socket and set the socket buffer to auto (ravon::aravis::TransportConfig::loopback()).
#include <poll.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "fake_stereo/dsp_pty_server.hpp"
#include "fake_stereo/fake_camera.hpp"
#include "fake_stereo/head_pty_server.hpp"
#include "fake_stereo/loopback_address.hpp"
#include "fake_stereo/served_head.hpp"
#include "fake_stereo/source.hpp"
#include "fake_stereo/wall_cycle.hpp"

namespace {

std::atomic<bool> g_stop{false};
void request_stop(int) {
  g_stop = true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ravon::fake_stereo;
  CLI::App app{
      "Serve a stereo pair of fake GigE Vision cameras (Aravis) from a dataset, a recording or "
      "synthetic images, with the source's own time stamps. While it runs, the commands 'stop [left|right]' "
      "and 'start [left|right]' on stdin unplug and plug in a camera."};
  SourceOptions source;
  FakeCameraOptions left{"127.0.0.1", "RAVON-L", false, 0, 0};
  FakeCameraOptions right{"127.0.0.2", "RAVON-R", true, 0, 0};
  double rate_hz = 0;
  double lost_per_thousand = 0;
  std::string cameras = "both";
  double duration_s = 0;
  std::string dsp_pty;
  std::string head_profile = "fixed";
  app.add_option("--source", source.kind,
                 "Image source: synthetic, dataset (KITTI or ASL folder), recording (ravon ASL recording), "
                 "sim (the simulated world)")
      ->check(CLI::IsMember({"synthetic", "dataset", "recording", "sim"}));
  app.add_option("--path", source.path, "Folder of the dataset or recording");
  app.add_option("--sim-scenario", source.sim_scenario,
                 "Simulated world's scenario: track20, loop, stop, slip");
  app.add_option("--sim-seed", source.sim_seed, "Simulated world's random seed");
  app.add_option("--first-frame", source.first_frame, "First source pair to serve (start)");
  app.add_option("--max-frames", source.max_frames, "Pairs to serve from the first on (stop); they repeat");
  app.add_option("--synthetic-width", source.synthetic.width, "Synthetic image width");
  app.add_option("--synthetic-height", source.synthetic.height, "Synthetic image height");
  app.add_option("--synthetic-frames", source.synthetic.frames, "Synthetic pairs");
  app.add_option("--fps", rate_hz, "Frame rate; 0 serves at the source's own rate")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--loss", lost_per_thousand, "GVSP packets lost on purpose, per thousand")
      ->check(CLI::Range(0.0, 1000.0));
  app.add_option("--left-serial", left.serial, "Serial number of the left camera");
  app.add_option("--right-serial", right.serial, "Serial number of the right camera");
  app.add_option("--left-address", left.address, "IPv4 address the left camera listens on");
  app.add_option("--right-address", right.address, "IPv4 address the right camera listens on");
  app.add_option("--cameras", cameras,
                 "Serve both cameras, or only the left or the right one (for restart tests)")
      ->check(CLI::IsMember({"both", "left", "right"}));
  app.add_option("--duration", duration_s, "Seconds to serve; 0 serves until SIGINT or SIGTERM");
  app.add_option(
      "--dsp-pty", dsp_pty,
      "Also serve the simulated world's encoder DSP and pan/tilt unit (--source sim), in step with the "
      "images, on an SLCAN adapter emulated on a pty linked at this path (a bench rig's can.device). They "
      "keep step at the initial frame rate; a driver that changes the cameras' rate leaves them behind. "
      "The unit takes position, velocity and stop commands (0x198) there and acknowledges them; the "
      "images are rendered beforehand with the scripted --head-profile, so a commanded move changes the "
      "angles the unit reports, not the images");
  app.add_option("--head-profile", head_profile,
                 "The simulated head's scripted profile, which the images are rendered with and which the "
                 "pan/tilt unit on --dsp-pty reports until its first command: fixed (the unit reports 0, 0), "
                 "sinusoid, steps or held (at 30 degrees of pan all along). It repeats with the images' "
                 "cycle, jumping back with them")
      ->check(CLI::IsMember(ravon::mocks::sim::head_profile_names()))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (!dsp_pty.empty() && source.kind != "sim") {
    spdlog::error("--dsp-pty serves the simulated world's DSP: it needs --source sim, not {}", source.kind);
    return 2;
  }
  if (head_profile != "fixed" && source.kind != "sim") {
    spdlog::error("--head-profile moves the simulated world's head: it needs --source sim, not {}",
                  source.kind);
    return 2;
  }
  source.head_profile = *ravon::mocks::sim::head_profile_from_name(head_profile);

  source.synthetic.rate_hz = rate_hz > 0 ? rate_hz : source.synthetic.rate_hz;
  auto library = load_library(source);
  if (!library) {
    spdlog::error("{}", library.error().message);
    return 1;
  }
  std::vector<FakeCameraOptions> wanted;
  if (cameras != "right") wanted.push_back(left);
  if (cameras != "left") wanted.push_back(right);
  std::vector<std::unique_ptr<FakeCamera>> served(wanted.size());
  for (FakeCameraOptions& options : wanted) {
    options.rate_hz = rate_hz;
    options.lost_per_thousand = lost_per_thousand;
    if (auto status = ensure_local_address(options.address); !status) {
      spdlog::error("{} camera: {}", options.right ? "right" : "left", status.error().message);
      return 1;
    }
  }
  const auto start_camera = [&](std::size_t i) {
    if (served[i]) return true;
    auto camera = FakeCamera::start(*library, wanted[i]);
    if (!camera) {
      spdlog::error("{}", camera.error().message);
      return false;
    }
    served[i] = std::move(*camera);
    std::printf("serving %s camera %s on %s: %zu frames of %dx%d Mono8, loss %.1f per 1000\n",
                wanted[i].right ? "right" : "left", wanted[i].serial.c_str(), wanted[i].address.c_str(),
                library->frames().size(), library->width(), library->height(), lost_per_thousand);
    return true;
  };
  std::unique_ptr<DspPtyServer> dsp;
  std::unique_ptr<HeadPtyServer> head;
  if (!dsp_pty.empty()) {
    auto timeline = sim_dsp_timeline(source, library->frames().size());
    if (!timeline) {
      spdlog::error("simulated DSP: {}", timeline.error().message);
      return 1;
    }
    auto unit = sim_served_head(source, library->frames().size());
    if (!unit) {
      spdlog::error("simulated pan/tilt unit: {}", unit.error().message);
      return 1;
    }
    auto adapter = ravon::mocks::can::SlcanPtyAdapter::create(std::filesystem::path(dsp_pty));
    if (!adapter) {
      spdlog::error("SLCAN adapter: {}", adapter.error().message);
      return 1;
    }
    const std::shared_ptr<ravon::mocks::can::SlcanPtyAdapter> shared_adapter = std::move(*adapter);
    const std::size_t samples = timeline->samples.size();
    // As the cameras hold it: in whole microseconds.
    const std::int64_t camera_period_ns = initial_frame_period_ns(*library, rate_hz) / 1000 * 1000;
    const WallCycle cycle = WallCycle::of(timeline->cycle_ns, timeline->frame_period_ns, camera_period_ns);
    auto dsp_server = DspPtyServer::start(std::move(*timeline), camera_period_ns, shared_adapter);
    if (!dsp_server) {
      spdlog::error("simulated DSP: {}", dsp_server.error().message);
      return 1;
    }
    dsp = std::move(*dsp_server);
    auto head_server = HeadPtyServer::start(std::move(*unit), cycle, shared_adapter);
    if (!head_server) {
      spdlog::error("simulated pan/tilt unit: {}", head_server.error().message);
      return 1;
    }
    head = std::move(*head_server);
    std::printf(
        "serving the encoder DSP and the pan/tilt unit (head profile %s) on an SLCAN adapter on %s, "
        "linked at %s: %zu DSP samples per cycle\n",
        head_profile.c_str(), shared_adapter->slave_path().c_str(), dsp_pty.c_str(), samples);
  }
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    if (!start_camera(i)) return 1;
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::printf("ready\n");
  std::fflush(stdout);
  // Commands on stdin stop and start a camera as if it were unplugged and plugged in again:
  // "stop left", "start right", "stop" (both), "start" (both).
  bool commands_open = true;
  std::string command;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
  while (!g_stop && (duration_s <= 0 || std::chrono::steady_clock::now() < until)) {
    pollfd input{STDIN_FILENO, POLLIN, 0};
    if (!commands_open || poll(&input, 1, 50) <= 0) {
      if (!commands_open) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    char c = 0;
    if (read(STDIN_FILENO, &c, 1) != 1) {
      commands_open = false;
      continue;
    }
    if (c != '\n') {
      command += c;
      continue;
    }
    const bool stop = command.rfind("stop", 0) == 0;
    const bool start = command.rfind("start", 0) == 0;
    const std::string side =
        command.substr(command.find(' ') == std::string::npos ? command.size() : command.find(' ') + 1);
    for (std::size_t i = 0; i < wanted.size(); ++i) {
      if (!side.empty() && side != (wanted[i].right ? "right" : "left")) continue;
      if (stop && served[i]) {
        served[i].reset();
        std::printf("stopped %s camera\n", wanted[i].right ? "right" : "left");
      } else if (start) {
        start_camera(i);
      }
    }
    if (!stop && !start) spdlog::warn("unknown command '{}': use stop|start [left|right]", command);
    std::fflush(stdout);
    command.clear();
  }
  served.clear();
  if (dsp) {
    const DspServerStatistics statistics = dsp->statistics();
    std::printf("DSP: %llu frames sent, %llu due while the channel was closed, %llu refused\n",
                static_cast<unsigned long long>(statistics.sent),
                static_cast<unsigned long long>(statistics.channel_closed),
                static_cast<unsigned long long>(statistics.refused));
  }
  if (head) {
    const HeadServerStatistics statistics = head->statistics();
    std::printf(
        "pan/tilt unit: %llu frames sent, %llu due while the channel was closed, %llu refused; %llu commands "
        "taken, %llu command frames refused, %llu other frames from the host\n",
        static_cast<unsigned long long>(statistics.sent),
        static_cast<unsigned long long>(statistics.channel_closed),
        static_cast<unsigned long long>(statistics.refused),
        static_cast<unsigned long long>(statistics.head.commands),
        static_cast<unsigned long long>(statistics.head.refused_frames),
        static_cast<unsigned long long>(statistics.head.foreign_frames));
  }
  return 0;
}
