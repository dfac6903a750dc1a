// ravon-sweep: the disturber sweep of issue 9. Runs each scenario at each disturber coverage, the VO with
// the odometry filter off (vision only) and on (vision + wheel prediction), and prints one table; writes
// it as sweep.csv and draws it with gnuplot as sweep.png (end-point drift against coverage; the script beside
// it as sweep.gp) into the output folder, with every step's motion error against the simulator in frames.csv.
// --oracle adds a control run whose classifier is the simulator's disturber mask: what perfect wrong-flow
// classification alone would give.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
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
      for (const std::string& estimator : estimators) {
        ravon::sweep::RunOptions options{.scenario = *scenario,
                                         .seed = seed,
                                         .coverage = coverage / 100,
                                         .width = width,
                                         .height = height,
                                         .overlay_dir = overlays,
                                         .oracle = oracle,
                                         .estimator = estimator == "window" ? ravon::vo::Estimator::kWindow
                                                                            : ravon::vo::Estimator::kTwoFrame,
                                         .map = map,
                                         .map_picture_dir = output};
        spdlog::info("running {} at {}% coverage, {} estimator", name, coverage, estimator);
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
