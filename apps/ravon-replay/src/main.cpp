// ravon-replay: plays a ravon recording (ravon-record, ravon-sim).
//  - Pipeline mode (default): through the mocks into the odometry pipeline (playback camera with the
//    original stamps, CAN frames on a mock bus into the DSP decoder and the wheel odometry, stereo VO),
//    in real time (--real-time, --speed) or as fast as possible; writes vo_tum.txt and wheel_tum.txt.
//  - Bench mode (--bench): out to the hardware-in-the-loop bench with the original timing: the images
//    through ravon-fake-stereo (two fake GigE cameras), the CAN frames onto a SocketCAN interface, an SLCAN
//    adapter, or an SLCAN adapter emulated on a pty (--slcan-pty /tmp/ravon-bench-slcan, as bench.yaml
//    wants).
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "drivers/can/slcan_bus.hpp"
#include "drivers/can/socketcan_bus.hpp"
#include "mocks/can/slcan_pty_adapter.hpp"
#include "mocks/recording/recording_reader.hpp"
#include "replay/can_player.hpp"
#include "replay/pipeline_replay.hpp"
#include "rig/rig_config.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ravon;

std::atomic<bool> g_stop{false};
void request_stop(int) {
  g_stop = true;
}

struct BenchOptions {
  std::string can_interface;
  std::string slcan_device;
  std::string slcan_pty;
  std::uint32_t bitrate = 500'000;
  bool images = true;
  std::string fake_stereo;
  std::vector<std::string> fake_stereo_args;
};

// ravon-fake-stereo beside this program (the build tree, an install) or on PATH.
std::string find_fake_stereo() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    for (const fs::path& candidate :
         {self.parent_path() / "ravon-fake-stereo",
          self.parent_path().parent_path() / "ravon-fake-stereo" / "ravon-fake-stereo"}) {
      if (fs::exists(candidate, error)) return candidate.string();
    }
  }
  return "ravon-fake-stereo";
}

// The fake cameras as a child process; returns its pid once it printed "ready", or -1.
pid_t start_fake_stereo(const std::vector<std::string>& args) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(pipe_fds[1], STDOUT_FILENO);
    std::vector<char*> argv;
    for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    std::fprintf(stderr, "cannot run %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  if (pid < 0) {
    ::close(pipe_fds[0]);
    return -1;
  }
  bool ready = false;
  std::string line;
  char c = 0;
  while (!g_stop && !ready && ::read(pipe_fds[0], &c, 1) == 1) {
    if (c != '\n') {
      line += c;
      continue;
    }
    std::printf("fake stereo: %s\n", line.c_str());
    ready = line == "ready";
    line.clear();
  }
  if (!ready) {
    ::close(pipe_fds[0]);
    ::kill(pid, SIGTERM);
    ::waitpid(pid, nullptr, 0);
    return -1;
  }
  // Keep draining its output so it never blocks on a full pipe.
  std::thread([fd = pipe_fds[0]] {
    char bytes[256];
    while (::read(fd, bytes, sizeof bytes) > 0) {
    }
    ::close(fd);
  }).detach();
  return pid;
}

int run_bench(const fs::path& recording, const BenchOptions& options) {
  auto reader = mocks::recording::RecordingReader::open(recording);
  if (!reader) {
    spdlog::error("{}", reader.error().message);
    return 2;
  }
  std::vector<hal::CanFrame> frames;
  if (reader->has_stream("can0")) {
    auto read = reader->can_frames();
    if (!read) {
      spdlog::error("{}", read.error().message);
      return 2;
    }
    frames = std::move(*read);
  }
  std::unique_ptr<hal::CanBus> bus;
  std::unique_ptr<mocks::can::SlcanPtyAdapter> pty;
  replay::CanSink sink;
  if (!options.can_interface.empty()) {
    drivers::can::SocketCanConfig config;
    config.interface = options.can_interface;
    bus = std::make_unique<drivers::can::SocketCanBus>(config);
  } else if (!options.slcan_device.empty()) {
    bus = std::make_unique<drivers::can::SlcanBus>(
        drivers::can::SlcanConfig{options.slcan_device, options.bitrate});
  } else if (!options.slcan_pty.empty()) {
    auto adapter = mocks::can::SlcanPtyAdapter::create(fs::path(options.slcan_pty));
    if (!adapter) {
      spdlog::error("{}", adapter.error().message);
      return 2;
    }
    pty = std::move(*adapter);
    std::printf("SLCAN adapter emulated on %s, linked at %s\n", pty->slave_path().c_str(),
                options.slcan_pty.c_str());
    sink = [&pty](const hal::CanFrame& frame) { return pty->send(frame); };
  }
  if (bus) {
    if (auto status = bus->start(); !status) {
      spdlog::error("{}", status.error().message);
      return 2;
    }
    sink = [&bus](const hal::CanFrame& frame) { return bus->send(frame); };
  }
  pid_t fake_stereo = -1;
  if (options.images) {
    auto stereo = reader->stereo();
    if (!stereo) {
      spdlog::error("{}", stereo.error().message);
      return 2;
    }
    const auto& pairs = stereo->pairs;
    double span_s = 0;
    if (pairs.size() > 1) {
      const double period_ns = static_cast<double>(pairs.back().left_stamps.host_arrival.ns -
                                                   pairs.front().left_stamps.host_arrival.ns) /
                               static_cast<double>(pairs.size() - 1);
      span_s = period_ns * static_cast<double>(pairs.size()) * 1e-9;
    }
    std::vector<std::string> args{options.fake_stereo,
                                  "--source",
                                  "recording",
                                  "--path",
                                  recording.string(),
                                  "--max-frames",
                                  std::to_string(pairs.size()),
                                  "--duration",
                                  std::to_string(std::max(span_s, 0.1))};
    args.insert(args.end(), options.fake_stereo_args.begin(), options.fake_stereo_args.end());
    fake_stereo = start_fake_stereo(args);
    if (fake_stereo < 0) {
      spdlog::error("ravon-fake-stereo ({}) did not get ready", options.fake_stereo);
      return 2;
    }
  }
  if (pty) {
    // An adapter forwards the bus only once its host opened the channel ('O'): so does the emulation.
    std::printf("waiting for the host to open the SLCAN channel on %s\n", options.slcan_pty.c_str());
    std::fflush(stdout);
    while (!g_stop && !pty->channel_open()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::optional<replay::CanPlayer> player;
  if (sink && !frames.empty()) {
    player.emplace(frames, 1.0, sink);
    player->play(std::chrono::steady_clock::now());
  }
  while (!g_stop) {
    const bool can_done = !player || player->finished();
    bool images_done = fake_stereo < 0;
    if (!images_done) images_done = ::waitpid(fake_stereo, nullptr, WNOHANG) == fake_stereo;
    if (images_done) fake_stereo = -1;
    if (can_done && images_done) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (player) player->stop();
  if (pty) pty->drain(std::chrono::seconds(2));
  if (fake_stereo > 0) {
    ::kill(fake_stereo, SIGTERM);
    ::waitpid(fake_stereo, nullptr, 0);
  }
  if (player) {
    const auto& statistics = player->statistics();
    std::printf("CAN: %llu of %zu frames sent, %llu refused, at most %.2f ms late\n",
                static_cast<unsigned long long>(statistics.sent), frames.size(),
                static_cast<unsigned long long>(statistics.failed),
                static_cast<double>(statistics.max_late_ns) * 1e-6);
    if (statistics.failed > 0) return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Play a ravon recording: through the mocks into the odometry pipeline (default; real time or as fast "
      "as "
      "possible), or out to the bench with the original timing (--bench: images through ravon-fake-stereo, "
      "CAN "
      "frames onto SocketCAN, an SLCAN adapter or an SLCAN adapter emulated on a pty)."};
  std::string recording;
  bool real_time = false;
  double speed = 1.0;
  std::string config_file;
  std::string output = "ravon-replay-out";
  bool bench = false;
  bool no_images = false;
  BenchOptions bench_options;
  bench_options.fake_stereo = find_fake_stereo();
  std::string left_address, right_address, left_serial, right_serial;
  app.add_option("recording", recording, "Recording folder (holding cam0/, or its parent holding mav0/)")
      ->required();
  app.add_flag("--real-time", real_time,
               "Pipeline: play with the recorded spacing instead of as fast as possible");
  app.add_option("--speed", speed, "Pipeline, real time: 2 plays twice as fast")->check(CLI::PositiveNumber);
  app.add_option("--config", config_file,
                 "Rig file for the wheel geometry and the VO parameters (default: the recording's rig.yaml)");
  app.add_option("--output,-o", output,
                 "Pipeline: folder for vo_tum.txt and wheel_tum.txt (both world_from_vehicle, in the "
                 "vehicle's axes)")
      ->capture_default_str();
  app.add_flag("--bench", bench, "Play out to the bench instead of into the pipeline");
  app.add_option("--can-interface", bench_options.can_interface, "Bench: SocketCAN interface to send on");
  app.add_option("--slcan-device", bench_options.slcan_device, "Bench: SLCAN adapter tty to send through");
  app.add_option(
      "--slcan-pty", bench_options.slcan_pty,
      "Bench: emulate an SLCAN adapter on a pty linked at this path (e.g. /tmp/ravon-bench-slcan)");
  app.add_option("--bitrate", bench_options.bitrate, "Bench, SLCAN adapter: bit rate")->capture_default_str();
  app.add_flag("--no-images", no_images, "Bench: CAN frames only, no fake cameras");
  app.add_option("--fake-stereo", bench_options.fake_stereo, "Bench: the ravon-fake-stereo program")
      ->capture_default_str();
  app.add_option("--left-address", left_address, "Bench: left fake camera's address");
  app.add_option("--right-address", right_address, "Bench: right fake camera's address");
  app.add_option("--left-serial", left_serial, "Bench: left fake camera's serial");
  app.add_option("--right-serial", right_serial, "Bench: right fake camera's serial");
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);

  if (bench) {
    bench_options.images = !no_images;
    const auto pass = [&](const char* flag, const std::string& value) {
      if (value.empty()) return;
      bench_options.fake_stereo_args.emplace_back(flag);
      bench_options.fake_stereo_args.push_back(value);
    };
    pass("--left-address", left_address);
    pass("--right-address", right_address);
    pass("--left-serial", left_serial);
    pass("--right-serial", right_serial);
    return run_bench(recording, bench_options);
  }

  replay::PipelineOptions options;
  options.real_time = real_time;
  options.speed = speed;
  std::error_code error;
  if (config_file.empty()) {
    for (const fs::path& candidate :
         {fs::path(recording) / "rig.yaml", fs::path(recording) / "mav0" / "rig.yaml"}) {
      if (fs::exists(candidate, error)) config_file = candidate.string();
    }
  }
  if (!config_file.empty()) {
    auto rig = rig::load_rig(config_file);
    if (!rig) {
      spdlog::error("{}", rig.error().message);
      return 2;
    }
    if (auto fixed = rig::require_fixed_cameras(*rig, "ravon-replay"); !fixed) {
      spdlog::error("{}", fixed.error().message);
      return 2;
    }
    options.wheels = rig->wheels;
    options.vo = rig->vo;
    options.decoder = rig->can.decoder;
  }
  auto result = replay::replay_pipeline(recording, options, &g_stop);
  if (!result) {
    spdlog::error("{}", result.error().message);
    return 2;
  }
  if (auto status = replay::write_trajectories(*result, output); !status) {
    spdlog::error("{}", status.error().message);
    return 1;
  }
  std::size_t tracked = 0;
  for (const auto& pose : result->poses) tracked += pose.ok ? 1 : 0;
  std::printf(
      "replayed %zu pairs (%zu tracked, %llu unreadable), %llu CAN frames, %llu wheel samples, %zu "
      "odometry poses in %.1f s; trajectories in %s\n",
      result->poses.size(), tracked, static_cast<unsigned long long>(result->read_errors),
      static_cast<unsigned long long>(result->can_frames),
      static_cast<unsigned long long>(result->wheel_samples), result->wheel_odometry.size(), result->seconds,
      output.c_str());
  return 0;
}
