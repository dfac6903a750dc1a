// ravon-sweep: the disturber sweep of issue 9. Runs each scenario at each disturber coverage, the VO with
// the odometry filter off (vision only) and on (vision + wheel prediction), and prints one table; writes
// it as sweep.csv and draws it with gnuplot as sweep.png (end-point drift against coverage; the script beside
// it as sweep.gp) into the output folder, with every step's motion error against the simulator in frames.csv.
// --oracle adds a control run whose classifier is the simulator's disturber mask: what perfect wrong-flow
// classification alone would give.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "plots/gnuplot.hpp"
#include "sweep_output.hpp"
#include "sweep_plot.hpp"
#include "sweep_run.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Disturber sweep: VO drift, ATE, failures and wrong-flow precision/recall against disturber "
      "coverage, odometry filter off and on, on the simulated world"};
  std::vector<std::string> scenarios{"track20", "loop"};
  std::vector<double> coverages{0, 10, 25, 40, 60};
  std::uint64_t seed = 1;
  std::string output = "sweep-out";
  int width = 640, height = 480;
  app.add_option("--scenario", scenarios, "scenarios: track20, loop, stop, slip")->capture_default_str();
  app.add_option("--coverage", coverages, "disturber coverages in percent of the image")
      ->capture_default_str();
  app.add_option("--seed", seed, "the simulated world's seed")->capture_default_str();
  app.add_option("--width", width, "image width (the rig's focal length scales with it)")
      ->capture_default_str();
  app.add_option("--height", height, "image height")->capture_default_str();
  bool oracle = false;
  app.add_flag(
      "--oracle", oracle,
      "also run the oracle control: the filter-on prediction with the gate replaced by the simulator's "
      "disturber masks (every track starting or ending on a disturber dropped, the pose never overruled)");
  bool map = false;
  app.add_flag("--map", map,
               "also build the local obstacle map from the filter-on run, with and without the wrong-flow "
               "masking, and score it against the simulator: obstacle precision and recall within 10 m of "
               "the path, and ghosts 2 s after a disturber left a cell");
  std::vector<std::string> estimators{"two-frame", "window"};
  app.add_option("--estimator", estimators, "VO estimators, each run on the same frames: two-frame, window")
      ->check(CLI::IsMember({"two-frame", "window"}))
      ->capture_default_str();
  std::string head_profile = "fixed";
  app.add_option("--head", head_profile,
                 "the cameras on the simulated pan/tilt unit: fixed, sinusoid (pan +-amplitude at the "
                 "frequency), steps (a new seeded target every 3 s at 60 deg/s), held (at the pan and tilt "
                 "amplitudes for the whole drive: the control for looking sideways without moving)")
      ->check(CLI::IsMember(ravon::mocks::sim::head_profile_names()))
      ->capture_default_str();
  double head_pan_deg = 30, head_tilt_deg = 0, head_frequency_hz = 0.2;
  app.add_option("--head-pan-deg", head_pan_deg, "the head's pan amplitude, degrees")->capture_default_str();
  app.add_option("--head-tilt-deg", head_tilt_deg,
                 "the head's tilt amplitude, degrees (tilt swings at half the pan's frequency)")
      ->capture_default_str();
  app.add_option("--head-frequency-hz", head_frequency_hz, "the sinusoid's pan frequency")
      ->capture_default_str();
  std::vector<double> head_lags_ms{0};
  app.add_option("--head-lag-ms", head_lags_ms,
                 "timing errors on purpose: the unit stamps its angles this late (each value is one run)")
      ->capture_default_str();
  std::vector<std::string> head_lookups{"interpolated"};
  app.add_option("--head-lookup", head_lookups,
                 "how each frame's extrinsics come from the unit's samples: interpolated at the exposure's "
                 "middle, last-before (the unit's last sample before it, as stored: the misuse), or truth (a "
                 "control: the simulator's true head pose)")
      ->check(CLI::IsMember({"interpolated", "last-before", "truth"}))
      ->capture_default_str();
  std::string overlays;
  app.add_option("--overlays", overlays,
                 "folder to save the filter-on flow overlay of every frame as PNG (kept flow blue, rejected "
                 "yellow); off when empty");
  app.add_option(
         "--output", output,
         "folder for sweep.csv, frames.csv (per step), and sweep.png with its gnuplot script sweep.gp")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  if (map) {
    std::error_code made;
    std::filesystem::create_directories(output, made);
    if (made) {
      spdlog::error("--output {}: {}", output, made.message());
      return 1;
    }
  }
  if (!overlays.empty()) {
    std::error_code made;
    std::filesystem::create_directories(overlays, made);
    if (made) {
      spdlog::error("--overlays {}: {}", overlays, made.message());
      return 1;
    }
  }
  std::vector<ravon::sweep::CellResult> cells;
  for (const std::string& name : scenarios) {
    auto scenario = ravon::mocks::sim::scenario_from_name(name);
    if (!scenario) {
      spdlog::error("--scenario {}: {}", name, scenario.error().message);
      return 2;
    }
    for (const double coverage : coverages) {
      if (coverage < 0 || coverage > 100) {
        spdlog::error("--coverage {}: must lie in 0..100", coverage);
        return 2;
      }
      for (const std::string& estimator : estimators)
        for (const double lag_ms : head_lags_ms)
          for (const std::string& lookup : head_lookups) {
            ravon::sweep::RunOptions options{.scenario = *scenario,
                                             .seed = seed,
                                             .coverage = coverage / 100,
                                             .width = width,
                                             .height = height,
                                             .overlay_dir = overlays,
                                             .oracle = oracle,
                                             .estimator = estimator == "window"
                                                              ? ravon::vo::Estimator::kWindow
                                                              : ravon::vo::Estimator::kTwoFrame,
                                             .map = map,
                                             .map_picture_dir = output};
            options.head.profile = *ravon::mocks::sim::head_profile_from_name(head_profile);
            options.head.pan_amplitude_rad = head_pan_deg * ravon::mocks::sim::kRadPerDeg;
            options.head.tilt_amplitude_rad = head_tilt_deg * ravon::mocks::sim::kRadPerDeg;
            options.head.pan_frequency_hz = head_frequency_hz;
            options.head.tilt_frequency_hz = head_frequency_hz / 2;
            options.head.stamp_lag_ns = std::llround(lag_ms * 1e6);
            options.head_lookup = lookup == "last-before" ? ravon::sweep::HeadLookup::kLastBefore
                                  : lookup == "truth"     ? ravon::sweep::HeadLookup::kTruth
                                                          : ravon::sweep::HeadLookup::kInterpolated;
            spdlog::info("running {} at {}% coverage, {} estimator, head {}", name, coverage, estimator,
                         head_profile);
            auto cell = ravon::sweep::run_cell(options);
            if (!cell) {
              spdlog::error("{} at {}%: {}", name, coverage, cell.error().message);
              return 1;
            }
            cells.push_back(*cell);
          }
    }
  }
  ravon::sweep::print_table(std::cout, cells);
  if (map) ravon::sweep::print_map_table(std::cout, cells);
  std::error_code error;
  std::filesystem::create_directories(output, error);
  if (error) {
    spdlog::error("--output {}: {}", output, error.message());
    return 1;
  }
  const std::string csv = output + "/sweep.csv";
  for (const auto& status :
       {ravon::sweep::write_csv(csv, cells), ravon::sweep::write_frame_log(output + "/frames.csv", cells),
        ravon::sweep::write_plot(csv, ravon::sweep::sweep_panels(cells))}) {
    if (!status) {
      spdlog::error("{}", status.error().message);
      return 1;
    }
  }
  std::cout << "wrote " << csv << ", " << output << "/frames.csv and " << output << "/sweep.gp"
            << (ravon::plots::gnuplot_missing() ? " (no sweep.png: gnuplot is not on PATH)\n"
                                                : ", drawn as " + output + "/sweep.png\n");
  return 0;
}
