// ravon-record: records a rig's raw streams into an ASL recording (mocks/recording): both cameras with
// their device and host stamps, every CAN frame with its stamp and source, the wheel samples and the wheel
// odometry decoded from them, and a copy of the rig file. Sources: a rig file (GigE cameras, real or the
// fake bench, and its CAN backend), the simulated world, or paced synthetic pairs for the throughput check.
// Ends with frames offered, written and dropped. Exit status: 0 all written, 1 the recording failed (for
// example a full disk; everything before the error stays readable), 2 bad arguments or sources, 3 the
// recording is complete but pairs or CAN frames were dropped.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <thread>

#include "record/capture.hpp"
#include "record/recorder.hpp"
#include "record/sources.hpp"
#include "rig/rig_config.hpp"

namespace {

std::atomic<bool> g_stop{false};
void request_stop(int) {
  g_stop = true;
}

void print_counts(const char* name, const ravon::record::StreamCounts& counts) {
  std::printf("  %-11s offered %llu, written %llu, dropped %llu\n", name,
              static_cast<unsigned long long>(counts.offered),
              static_cast<unsigned long long>(counts.written),
              static_cast<unsigned long long>(counts.dropped));
}

void print_report(const ravon::record::RecorderReport& report, const ravon::record::CaptureSummary& capture,
                  int encoders) {
  std::printf("recording summary:\n");
  print_counts("pairs", report.pairs);
  print_counts("CAN frames", report.can_frames);
  std::printf("  wheel samples %llu, odometry rows %llu, DSP samples refused %llu\n",
              static_cast<unsigned long long>(report.wheel_samples),
              static_cast<unsigned long long>(report.odometry_rows),
              static_cast<unsigned long long>(report.dsp_rejected));
  if (report.pairs_refused > 0) {
    std::printf("  pairs refused by the writer %llu, the last: %s\n",
                static_cast<unsigned long long>(report.pairs_refused), report.last_refusal->message.c_str());
  }
  std::printf("  camera errors %llu, CAN errors %llu\n",
              static_cast<unsigned long long>(capture.camera_errors),
              static_cast<unsigned long long>(capture.can_errors));
  const double pairs = static_cast<double>(report.pairs.written);
  if (pairs > 0) {
    const double encode_ms = 1000 * report.encode_seconds / pairs;
    const double write_ms = 1000 * report.write_seconds / pairs;
    std::printf(
        "  %.1f s, %.1f pairs/s written; per pair: PNG encoding %.1f ms (%d encoder threads), writing "
        "%.2f ms; capacity about %.0f pairs/s\n",
        report.seconds, pairs / report.seconds, encode_ms, encoders, write_ms,
        std::min(encoders * 1000 / encode_ms, 1000 / std::max(write_ms, 1e-6)));
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ravon;
  CLI::App app{
      "Record a rig's raw streams into an ASL recording: cam0/cam1 PNGs with device and host stamps, every "
      "CAN frame (can0), the decoded wheel samples (wheels0) and wheel odometry (odometry0), and a copy of "
      "the "
      "rig file. Exit status: 0 complete, 1 the recording failed (disk full: what was written stays "
      "readable), 2 bad arguments or sources, 3 complete but something was dropped."};
  std::string config_file;
  bool sim = false;
  bool synthetic = false;
  std::string output;
  std::string scenario = "track20";
  bool as_fast = false;
  mocks::sim::SimConfig sim_config;
  record::SyntheticSourceOptions synthetic_options;
  record::CaptureLimits limits;
  record::RecorderOptions recorder_options;
  recorder_options.encoder_threads =
      static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1U, 4U));
  auto* config_option = app.add_option("--config", config_file, "Rig file (apps/rig/README.md)");
  auto* sim_option =
      app.add_flag("--sim", sim,
                   "Record the built-in simulated world with its DSP on a mock bus, and its rig as rig.yaml");
  auto* synthetic_option =
      app.add_flag("--synthetic", synthetic, "Record paced synthetic Mono8 pairs (throughput check; no CAN)");
  config_option->excludes(sim_option)->excludes(synthetic_option);
  sim_option->excludes(synthetic_option);
  app.add_option("--output,-o", output, "Recording folder to create (must be absent or empty)")->required();
  app.add_option("--scenario", scenario, "--sim: track20, loop, stop, slip")
      ->check(CLI::IsMember({"track20", "loop", "stop", "slip"}));
  app.add_option("--seed", sim_config.seed, "--sim: seed of the world");
  app.add_flag("--as-fast-as-possible", as_fast, "--sim: render as fast as possible instead of in real time");
  app.add_option("--width", synthetic_options.width, "--synthetic: image width")->capture_default_str();
  app.add_option("--height", synthetic_options.height, "--synthetic: image height")->capture_default_str();
  app.add_option("--fps", synthetic_options.rate_hz, "--synthetic: pairs per second")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--frames", synthetic_options.frames, "--synthetic: pairs to serve")->capture_default_str();
  app.add_option("--duration", limits.duration_s,
                 "Stop after this many seconds (0: until the source ends or "
                 "Ctrl-C)");
  app.add_option("--max-pairs", limits.max_pairs, "Stop after this many pairs (0: no limit)");
  app.add_option("--queue-pairs", recorder_options.pair_slots, "Pairs that may wait to be written")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--encoders", recorder_options.encoder_threads, "PNG encoder threads")
      ->check(CLI::Range(1, 32))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (config_file.empty() && !sim && !synthetic) {
    std::fprintf(stderr, "give --config RIG.yaml, --sim or --synthetic (see --help)\n");
    return 2;
  }

  hal::Result<record::RecordSources> sources = hal::make_error(hal::ErrorCode::kConfig, "no source");
  if (!config_file.empty()) {
    auto rig = rig::load_rig(config_file);
    if (!rig) {
      spdlog::error("{}", rig.error().message);
      return 2;
    }
    sources = record::open_rig_sources(*rig, config_file);
  } else if (sim) {
    sim_config.scenario = *mocks::sim::scenario_from_name(scenario);
    sources = record::open_sim_sources(sim_config, !as_fast);
  } else {
    sources = record::open_synthetic_sources(synthetic_options);
  }
  if (!sources) {
    spdlog::error("{}", sources.error().message);
    return 2;
  }
  recorder_options.wheels = sources->wheels;
  recorder_options.decoder = sources->decoder;
  auto recorder = record::Recorder::create(output, sources->calibration, recorder_options);
  if (!recorder) {
    spdlog::error("{}", recorder.error().message);
    return recorder.error().code == hal::ErrorCode::kIo ? 1 : 2;
  }
  for (const auto& file : sources->copies) {
    const std::string name = file == sources->copies.front() && !config_file.empty()
                                 ? std::string("rig.yaml")
                                 : file.filename().string();  // where the rig.yaml copy finds it
    if (auto status = (*recorder)->copy_file(file, name); !status) {
      spdlog::error("{}", status.error().message);
      return 1;
    }
  }
  if (!sources->rig_yaml.empty()) {
    if (auto status = (*recorder)->write_file("rig.yaml", sources->rig_yaml); !status) {
      spdlog::error("{}", status.error().message);
      return 1;
    }
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  spdlog::info("recording {} into {} ({} encoder threads, {} pair slots)", sources->description, output,
               recorder_options.encoder_threads, recorder_options.pair_slots);
  auto capture = record::run_capture(*sources, **recorder, g_stop, limits);
  const record::RecorderReport report = (*recorder)->finish();
  if (!capture) {
    spdlog::error("{}", capture.error().message);
    return 2;
  }
  print_report(report, *capture, recorder_options.encoder_threads);
  if (report.failure) {
    spdlog::error("recording stopped: {}; everything written before it is readable in {}",
                  report.failure->message, output);
    return 1;
  }
  if (g_stop) std::printf("stopped by signal; files flushed\n");
  return report.pairs.dropped + report.can_frames.dropped > 0 ? 3 : 0;
}
