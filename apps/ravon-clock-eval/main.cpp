// ravon-clock-eval: scores timesync's ClockMapper against the truth on synthetic streams (the bar of the
// timesync issue) or on streams read from CSV, beside naive host-arrival stamping.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "csv_report.hpp"
#include "csv_stream.hpp"
#include "synthetic_report.hpp"
#include "synthetic_stream.hpp"

namespace ce = ravon::clock_eval;

int main(int argc, char** argv) {
  CLI::App app{"Score timesync's clock mapper against the truth: synthetic streams (default) or CSV files"};
  ce::SyntheticRun run;
  ravon::timesync::ClockMapperConfig& config = run.config;
  double window_s = static_cast<double>(config.envelope.window_ns) * 1e-9;
  double slope_limit_ppm = config.envelope.max_abs_slope * 1e6;
  std::int64_t latency_ns = 1'000'000;
  std::vector<std::string> csv_files;
  ce::CsvClock csv_clock;
  unsigned counter_bits = csv_clock.counter_bits;
  std::optional<double> skew_ppm;
  std::string write_dir;
  bool check = false;
  app.add_option("--seeds", run.seeds, "Seeds per synthetic variant")->check(CLI::PositiveNumber);
  app.add_option("--skip-s", run.skip_s, "Seconds at the start of each stream left out of the score")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--window-s", window_s, "Estimator window in seconds")->check(CLI::PositiveNumber);
  app.add_option("--slope-limit-ppm", slope_limit_ppm,
                 "Largest device skew the mapper accepts (ppm); samples beyond it are counted as `beyond`")
      ->check(CLI::Range(0.001, 99'999.0))
      ->capture_default_str();
  bool hull_edge = false;
  app.add_flag("--hull-edge", hull_edge,
               "Use Zhang et al.'s hull edge at the mean instead of the posterior mean");
  app.add_option("--latency-ns", latency_ns,
                 "Configured constant transport latency (the synthetic streams use 1 ms)")
      ->check(CLI::NonNegativeNumber);
  auto* csv =
      app.add_option("--csv", csv_files,
                     "Score these files instead: one `device,host_ns,true_ns` line per sample (device: "
                     "the raw counter in its ticks), optionally after the header "
                     "`device_ns,host_ns,true_ns` or `device_ticks,host_ns,true_ns`")
          ->check(CLI::ExistingFile);
  app.add_option("--ticks-per-second", csv_clock.ticks_per_second,
                 "Tick rate of the CSV files' device counter (1000000 for a us counter)")
      ->check(CLI::Range(std::uint64_t{1}, ravon::timesync::kMaxTicksPerSecond))
      ->capture_default_str()
      ->needs(csv);
  app.add_option("--counter-bits", counter_bits,
                 "Width of the CSV files' device counter: it wraps after this many bits and is unwrapped "
                 "as for a live device (32 for the DSP's and the pan/tilt unit's us counters)")
      ->check(CLI::Range(2, 64))
      ->capture_default_str()
      ->needs(csv);
  app.add_option("--skew-ppm", skew_ppm,
                 "Give every synthetic stream this device skew (ppm) instead of one drawn within +-100 ppm")
      ->excludes(csv);
  app.add_option("--write-csv", write_dir, "Write the synthetic streams of seed 1 to this folder")
      ->check(CLI::ExistingDirectory)
      ->excludes(csv);
  app.add_flag("--check", check, "Exit with 1 when a synthetic variant misses the bar");
  CLI11_PARSE(app, argc, argv);

  config.transport_latency_ns = latency_ns;
  if (hull_edge) config.envelope.estimate = ravon::timesync::EnvelopeEstimate::kHullEdge;
  config.envelope.window_ns = static_cast<std::int64_t>(window_s * 1e9);
  config.envelope.min_hull_span_ns = std::min(config.envelope.min_hull_span_ns, config.envelope.window_ns);
  config.envelope.max_abs_slope = slope_limit_ppm * 1e-6;
  if (auto valid = ravon::timesync::validate(config); !valid) {
    spdlog::error("{}", valid.error().message);
    return 2;
  }
  csv_clock.counter_bits = static_cast<std::uint8_t>(counter_bits);
  run.shape.skew_ppm = skew_ppm;

  if (!csv_files.empty()) {
    ce::print_csv_header();
    for (const std::string& path : csv_files) {
      if (auto reported = ce::report_csv_stream(path, csv_clock, config, run.skip_s); !reported) {
        spdlog::error("{}", reported.error().message);
        return 2;
      }
    }
    return 0;
  }

  if (!write_dir.empty()) {
    for (ce::Variant variant : ce::all_variants()) {
      const std::string path = write_dir + "/" + ce::to_string(variant) + ".csv";
      if (auto written = ce::write_csv_stream(ce::make_stream(variant, run.shape, 1), path); !written) {
        spdlog::error("{}", written.error().message);
        return 2;
      }
      spdlog::info("wrote {}", path);
    }
    return 0;
  }

  ce::print_synthetic_header(run);
  bool all_met = true;
  for (ce::Variant variant : ce::all_variants())
    all_met = ce::report_variant(variant, run, ce::Bar{}) && all_met;
  return check && !all_met ? 1 : 0;
}
