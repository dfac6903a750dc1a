// Sustained stereo streaming over loopback: two 1241x376 Mono8 fake GigE cameras at 30 fps
// (ravon-fake-stereo, started as a child process) into the Aravis driver, for RAVON_BENCH_SECONDS (default
// 60) seconds. Reports the pairs delivered, the frames lost and the CPU the driver used (this process: the
// driver's threads and Aravis's stream threads; the fake cameras run in the child and are not counted). Run
// by hand: build/<dir>/tests/bench/aravis_stream_bench  (needs 127.0.6.1 and 127.0.6.2 on lo, added when run
// as root). RAVON_FAKE_STEREO overrides the path of the ravon-fake-stereo binary.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "../aravis/child_process.hpp"
#include "drivers/aravis/stereo_camera.hpp"
#include "fake_stereo/loopback_address.hpp"

namespace {

using namespace std::chrono_literals;

double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
}

std::string server_path() {
  if (const char* path = std::getenv("RAVON_FAKE_STEREO")) return path;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  return (self.parent_path() / ".." / ".." / "apps" / "ravon-fake-stereo" / "ravon-fake-stereo").string();
}

void BM_StereoStream1241x376At30Fps(benchmark::State& state) {
  const double seconds =
      std::getenv("RAVON_BENCH_SECONDS") ? std::atof(std::getenv("RAVON_BENCH_SECONDS")) : 60.0;
  for (const char* address : {"127.0.6.1", "127.0.6.2"}) {
    if (auto status = ravon::fake_stereo::ensure_local_address(address); !status) {
      state.SkipWithError(status.error().message.c_str());
      return;
    }
  }
  auto server = ravon::aravis::testing::ChildProcess::start(
      {server_path(), "--left-address", "127.0.6.1", "--right-address", "127.0.6.2", "--left-serial",
       "BENCH-L", "--right-serial", "BENCH-R", "--synthetic-width", "1241", "--synthetic-height", "376",
       "--synthetic-frames", "60", "--fps", "30"},
      "ready", 30s);
  if (!server.running()) {
    state.SkipWithError(("ravon-fake-stereo did not start: " + server.output()).c_str());
    return;
  }
  ravon::aravis::StereoRigConfig config;
  config.left.id = "BENCH-L";
  config.right.id = "BENCH-R";
  config.transport = ravon::aravis::TransportConfig::loopback();
  auto camera = ravon::aravis::AravisStereoCamera::open(config);
  if (!camera) {
    state.SkipWithError(camera.error().message.c_str());
    return;
  }
  std::uint64_t pairs = 0;
  std::uint64_t checksum = 0;
  double cpu = 0;
  double wall = 0;
  for (auto _ : state) {
    (void)(*camera)->start();
    const double cpu_start = cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    const auto until = start + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      auto pair = (*camera)->receive(500ms);
      if (!pair) continue;
      checksum += pair->left.image.data()[0] + pair->right.image.data()[0];
      ++pairs;
    }
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cpu = cpu_seconds() - cpu_start;
    (*camera)->stop();
  }
  benchmark::DoNotOptimize(checksum);
  const ravon::aravis::RigStatistics statistics = (*camera)->rig_statistics();
  const auto lost = [](const ravon::aravis::CameraStreamStatistics& camera_statistics) {
    return static_cast<double>(camera_statistics.incomplete + camera_statistics.timed_out +
                               camera_statistics.other_failures + camera_statistics.underruns);
  };
  state.counters["seconds"] = wall;
  state.counters["pairs"] = static_cast<double>(pairs);
  state.counters["pairs_per_s"] = static_cast<double>(pairs) / wall;
  state.counters["expected_pairs"] = 30.0 * wall;
  state.counters["left_frames"] = static_cast<double>(statistics.left.frames);
  state.counters["right_frames"] = static_cast<double>(statistics.right.frames);
  state.counters["left_lost"] = lost(statistics.left);
  state.counters["right_lost"] = lost(statistics.right);
  state.counters["missing_packets"] =
      static_cast<double>(statistics.left.missing_packets + statistics.right.missing_packets);
  state.counters["unmatched"] =
      static_cast<double>(statistics.pairing.unmatched_left + statistics.pairing.unmatched_right);
  state.counters["overflow_pairs"] = static_cast<double>(statistics.pairing.overflow_pairs);
  state.counters["backlog_drops"] = static_cast<double>(statistics.pairing.backlog_drops);
  state.counters["driver_cpu_percent_of_one_core"] = 100.0 * cpu / wall;
}
BENCHMARK(BM_StereoStream1241x376At30Fps)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
