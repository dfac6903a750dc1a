// ravon-sim: renders a drive through the built-in simulated world into an ASL recording.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>

#include "mocks/sim/world.hpp"
#include "sim_recorder.hpp"

namespace {

void print_progress(std::size_t done, std::size_t total) {
  if (isatty(STDERR_FILENO) == 0) return;
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(kWidth * done / std::max<std::size_t>(total, 1));
  std::fprintf(stderr, "\r[%-*s] %zu/%zu frames", kWidth,
               std::string(static_cast<std::size_t>(filled), '#').c_str(), done, total);
  if (done == total) std::fputc('\n', stderr);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ravon;
  CLI::App app{
      "Render a drive through ravon's simulated world into an ASL recording (cam0/cam1 with raw stamps, "
      "disturber masks, ground truth, encoder DSP wheel samples and their CAN frames)."};
  std::string scenario_name = "track20";
  std::string output;
  std::size_t max_frames = std::numeric_limits<std::size_t>::max();
  bool distorted = false;
  mocks::sim::SimConfig config;
  app.add_option("--scenario", scenario_name, "Drive: track20 (~20 m), loop (~78 m), stop, slip")
      ->check(CLI::IsMember({"track20", "loop", "stop", "slip"}))
      ->capture_default_str();
  app.add_option("--seed", config.seed, "Seed of the world, the noise and the disturbers")
      ->capture_default_str();
  app.add_option("--width", config.rig.width, "Image width in pixels")->capture_default_str();
  app.add_option("--height", config.rig.height, "Image height in pixels")->capture_default_str();
  app.add_option("--coverage", config.disturbers.coverage,
                 "Share of the image covered by moving disturbers (0..1)")
      ->check(CLI::Range(0.0, 0.9))
      ->capture_default_str();
  app.add_option("--frames", max_frames, "Stop after this many frames (default: the whole drive)");
  app.add_flag("--distorted", distorted,
               "Render with radial-tangential lens distortion (unrectified images)");
  app.add_option("--output,-o", output, "Recording folder to create (default: sim-<scenario>-<seed>)");
  CLI11_PARSE(app, argc, argv);

  config.scenario = *mocks::sim::scenario_from_name(scenario_name);
  config.rig.cx = (config.rig.width - 1) / 2.0;
  config.rig.cy = (config.rig.height - 1) / 2.0;
  if (distorted) config.rig.distortion = {-0.28, 0.07, 0.0002, -0.0001, 0.0};
  if (output.empty()) output = "sim-" + scenario_name + "-" + std::to_string(config.seed);

  auto world = mocks::sim::SimWorld::create(config);
  if (!world) {
    spdlog::error("cannot build the simulated world: {}", world.error().message);
    return 2;
  }
  spdlog::info("rendering {} ({} frames, {}x{}, disturbers {:.0f} %) into {}", scenario_name,
               std::min(max_frames, (*world)->frame_count()), config.rig.width, config.rig.height,
               config.disturbers.coverage * 100, output);
  auto summary = apps::record_simulation(**world, output, max_frames, print_progress);
  if (!summary) {
    spdlog::error("recording failed: {}", summary.error().message);
    return 1;
  }
  std::printf("wrote %s:\n", output.c_str());
  std::printf("  cam0, cam1: %zu stereo pairs (PNG, data.csv, stamps.csv, sensor.yaml)\n", summary->frames);
  std::printf("  mask0: %zu disturber masks (mean share %.1f %%)\n", summary->frames,
              summary->mean_disturber_share * 100);
  std::printf("  state_groundtruth_estimate0: %zu vehicle poses (data.csv, groundtruth_tum.txt)\n",
              summary->frames);
  std::printf("  wheels0: %zu encoder DSP samples; can0: %zu CAN frames\n", summary->wheel_samples,
              summary->can_frames);
  std::printf("  %.1f s, %.1f frames/s\n", summary->seconds,
              static_cast<double>(summary->frames) / summary->seconds);
  return 0;
}
