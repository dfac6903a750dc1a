// ravon-kitti-filter: issue 9 on real images. Runs a KITTI sequence (default: the 06 excerpt in
// ../shared/data) with pasted moving disturbers at each coverage, the VO with the odometry filter off
// (vision only) and on (vision + the prediction and gate from wheel odometry DERIVED from the ground
// truth), and prints one table; writes it as kitti_filter.csv, each step in frames.csv and the derived
// odometry as odometry.csv. --oracle adds a control run whose classifier is the paste mask: what perfect
// wrong-flow classification alone would give.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "kitti_output.hpp"
#include "kitti_run.hpp"

namespace {

std::string default_sequence() {
  const char* root = std::getenv("RAVON_SHARED_DATA");
  return (std::filesystem::path(root != nullptr ? root : "../shared/data") / "kitti/sequences/06").string();
}

}  // namespace

int main(int argc, char** argv) {
  namespace kf = ravon::kitti_filter;
  CLI::App app{
      "KITTI disturber sweep: VO drift, ATE, RPE, failures and wrong-flow precision/recall with pasted "
      "moving "
      "disturbers, odometry filter off and on; the wheel odometry is derived from the ground truth"};
  kf::RunOptions options;
  std::string sequence = default_sequence();
  std::vector<double> coverages{0, 10, 25, 40};
  std::string output = "kitti-filter-out";
  double time_offset_ms = -1;
  app.add_option("--sequence", sequence, "KITTI sequence folder (<root>/sequences/NN, poses in <root>/poses)")
      ->capture_default_str();
  app.add_option("--frames", options.frames, "use the first N frames; 0: all")->capture_default_str();
  app.add_option("--coverage", coverages, "pasted coverages in percent of the image (0..90)")
      ->capture_default_str();
  app.add_option("--paste-seed", options.paste.seed, "seed of the pasted disturbers")->capture_default_str();
  app.add_option("--patches", options.paste.patches, "number of pasted patches")->capture_default_str();
  std::vector<int> texture_range{options.paste.texture_low, options.paste.texture_high};
  app.add_option("--texture-range", texture_range, "grey levels of the pasted texture: low high")
      ->expected(2)
      ->capture_default_str();
  app.add_option("--odometry-seed", options.odometry.seed, "seed of the derived odometry's errors")
      ->capture_default_str();
  app.add_option("--scale-error", options.odometry.scale_error,
                 "wheel-radius scale error of the derived odometry (0.02 = distances 2 % long)")
      ->capture_default_str();
  app.add_option("--yaw-rate-noise", options.odometry.yaw_rate_sigma_rad_s,
                 "yaw-rate noise per odometry sample, rad/s (1 sigma)")
      ->capture_default_str();
  app.add_option("--tick", options.odometry.tick_m,
                 "encoder resolution, metres of wheel travel per tick; 0: none")
      ->capture_default_str();
  app.add_option("--odometry-rate", options.odometry.rate_hz, "odometry sample rate, Hz")
      ->capture_default_str();
  app.add_option("--time-offset-ms", time_offset_ms,
                 "odometry clock lag behind the cameras, ms; negative: drawn from the seed in [5, 20] ms")
      ->capture_default_str();
  std::vector<std::uint64_t> seeds;
  app.add_option("--seeds", seeds,
                 "run once per seed, each setting both the paste and the odometry seed (overrides both); "
                 "each run writes into <output>/seed<N>");
  app.add_flag(
      "--oracle", options.oracle,
      "also run the oracle control: the filter-on prediction with the gate replaced by the paste mask "
      "(every track starting or ending on a patch dropped, the pose never overruled)");
  app.add_option(
      "--overlays", options.overlay_dir,
      "folder to save the filter-on flow overlay of every frame as PNG (kept blue, rejected yellow)");
  app.add_option("--output", output, "folder for kitti_filter.csv, frames.csv (per step) and odometry.csv")
      ->capture_default_str();
  std::vector<std::string> estimators{"two-frame", "window"};
  app.add_option("--estimator", estimators, "VO estimators, each run on the same frames: two-frame, window")
      ->check(CLI::IsMember({"two-frame", "window"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  options.sequence = sequence;
  options.paste.texture_low = texture_range[0];
  options.paste.texture_high = texture_range[1];
  if (time_offset_ms >= 0) options.odometry.time_offset_s = time_offset_ms / 1000;
  for (const double coverage : coverages) {
    if (coverage < 0 || coverage > 90) {
      spdlog::error("--coverage {}: must lie in 0..90", coverage);
      return 2;
    }
  }
  // One run per seed; with several, each writes into its own subfolder.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> seed_pairs{
      {options.odometry.seed, options.paste.seed}};
  if (!seeds.empty()) {
    seed_pairs.clear();
    for (const std::uint64_t seed : seeds) seed_pairs.emplace_back(seed, seed);
  }
  const std::string overlay_root = options.overlay_dir;
  for (const auto& [odometry_seed, paste_seed] : seed_pairs) {
    options.odometry.seed = odometry_seed;
    options.paste.seed = paste_seed;
    const std::string suffix = seed_pairs.size() > 1 ? "/seed" + std::to_string(paste_seed) : "";
    const std::string folder = output + suffix;
    options.overlay_dir = overlay_root.empty() ? "" : overlay_root + suffix;
    for (const std::string& made_folder : {folder, options.overlay_dir}) {
      if (made_folder.empty()) continue;
      std::error_code made;
      std::filesystem::create_directories(made_folder, made);
      if (made) {
        spdlog::error("{}: {}", made_folder, made.message());
        return 1;
      }
    }
    auto run = kf::KittiFilterRun::create(options);
    if (!run) {
      spdlog::error("{}", run.error().message);
      return 1;
    }
    spdlog::info("{}", kf::describe_odometry(run->odometry()));
    std::vector<kf::CellResult> cells;
    for (const std::string& estimator : estimators) {
      for (const double coverage : coverages) {
        spdlog::info("running {} frames at {}% pasted coverage (paste seed {}), {} estimator", run->frames(),
                     coverage, paste_seed, estimator);
        auto cell = run->run_cell(coverage / 100, estimator == "window" ? ravon::vo::Estimator::kWindow
                                                                        : ravon::vo::Estimator::kTwoFrame);
        if (!cell) {
          spdlog::error("{}% coverage: {}", coverage, cell.error().message);
          return 1;
        }
        cells.push_back(*cell);
      }
    }
    std::cout << "paste seed " << paste_seed << ", ";
    kf::print_table(std::cout, *run, cells);
    for (const auto& status : {kf::write_csv(folder + "/kitti_filter.csv", *run, cells),
                               kf::write_frame_log(folder + "/frames.csv", cells),
                               kf::write_odometry_csv(folder + "/odometry.csv", *run)}) {
      if (!status) {
        spdlog::error("{}", status.error().message);
        return 1;
      }
    }
    std::cout << "wrote kitti_filter.csv, frames.csv and odometry.csv to " << folder << "\n\n";
  }
  return 0;
}
