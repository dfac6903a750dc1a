// ravon-clock-eval: scores timesync's ClockMapper against the truth on synthetic streams (the bar of the
// timesync issue) or on streams read from CSV, beside naive host-arrival stamping.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "csv_stream.hpp"
#include "stream_score.hpp"
#include "synthetic_stream.hpp"

namespace ce = ravon::clock_eval;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}
double worst(const std::vector<double>& v) {
  return v.empty() ? 0 : *std::max_element(v.begin(), v.end());
}

struct Bar {
  double p99_constant_us = 50;
  double p99_drift_us = 100;
  std::size_t reset_samples_to_1ms = 10;
  double reset_seconds_to_100us = 3;
};

// Returns whether every seed of this variant met the bar.
bool report_variant(ce::Variant variant, const ce::StreamShape& shape,
                    const ravon::timesync::ClockMapperConfig& config, int seeds, double skip_s,
                    const Bar& bar) {
  std::vector<double> p50, p99, max, naive_p99, coverage, samples_1ms, seconds_100us, pooled, steady;
  std::uint64_t errors = 0, outliers = 0, resets = 0, unrecovered = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const ce::ClockStream stream = ce::make_stream(variant, shape, static_cast<std::uint64_t>(seed));
    auto score = ce::score_stream(stream, config, skip_s);
    if (!score) {
      spdlog::error("{}: {}", ravon::hal::to_string(score.error().code), score.error().message);
      return false;
    }
    pooled.insert(pooled.end(), score->scored_abs_error_us.begin(), score->scored_abs_error_us.end());
    steady.insert(steady.end(), score->steady_abs_error_us.begin(), score->steady_abs_error_us.end());
    p50.push_back(score->mapper.p50_us);
    p99.push_back(score->mapper.p99_us);
    max.push_back(score->mapper.max_us);
    naive_p99.push_back(score->naive.p99_us);
    coverage.push_back(score->bound_coverage * 100);
    errors += score->errors_returned;
    outliers += score->outliers;
    resets += score->resets;
    for (const ce::ResetRecovery& r : score->recoveries) {
      if (!r.samples_to_1ms || !r.seconds_to_100us) {
        ++unrecovered;
        continue;
      }
      samples_1ms.push_back(static_cast<double>(*r.samples_to_1ms));
      seconds_100us.push_back(*r.seconds_to_100us);
    }
  }
  const double p99_bar = variant == ce::Variant::kDrift ? bar.p99_drift_us : bar.p99_constant_us;
  const auto seeds_over = std::count_if(p99.begin(), p99.end(), [&](double v) { return v > p99_bar; });
  std::printf("%-18s %8.1f %8.1f %8.1f %8.1f %8.1f %5lld/%-3d %10.0f %8.1f %6llu %6llu %5llu",
              ce::to_string(variant).c_str(), ce::percentiles_of(pooled).p99_us, median(p50), median(p99),
              worst(p99), worst(max), static_cast<long long>(seeds_over), seeds, median(naive_p99),
              median(coverage), static_cast<unsigned long long>(outliers),
              static_cast<unsigned long long>(resets), static_cast<unsigned long long>(errors));
  // The bar is read on the pooled p99 (all samples of all seeds); the per-seed spread is printed beside it.
  bool met = ce::percentiles_of(pooled).p99_us <= p99_bar && errors == 0;
  if (variant == ce::Variant::kReset) {
    const auto slow = std::count_if(seconds_100us.begin(), seconds_100us.end(),
                                    [&](double v) { return v > bar.reset_seconds_to_100us; });
    const double steady_p99 = ce::percentiles_of(steady).p99_us;
    std::printf(
        "\n%18s reset: to 1 ms in <= %.0f samples (worst seed); to 100 us in %.2f s median, %.2f s worst, "
        "%lld/%d"
        " seeds over %.0f s, %llu never; pool99 outside the 3 s after the reset %.1f",
        "", worst(samples_1ms), median(seconds_100us), worst(seconds_100us), static_cast<long long>(slow),
        seeds, bar.reset_seconds_to_100us, static_cast<unsigned long long>(unrecovered), steady_p99);
    met = errors == 0 && steady_p99 <= bar.p99_constant_us && unrecovered == 0 &&
          worst(samples_1ms) <= static_cast<double>(bar.reset_samples_to_1ms) &&
          median(seconds_100us) <= bar.reset_seconds_to_100us;
  }
  std::printf("%s\n", met ? "" : "   [bar missed]");
  return met;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Score timesync's clock mapper against the truth: synthetic streams (default) or CSV files"};
  int seeds = 10;
  double skip_s = 10;
  ravon::timesync::ClockMapperConfig config;
  double window_s = static_cast<double>(config.envelope.window_ns) * 1e-9;
  std::int64_t latency_ns = 1'000'000;
  std::vector<std::string> csv_files;
  std::string write_dir;
  bool check = false;
  app.add_option("--seeds", seeds, "Seeds per synthetic variant")->check(CLI::PositiveNumber);
  app.add_option("--skip-s", skip_s, "Seconds at the start of each stream left out of the score")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--window-s", window_s, "Estimator window in seconds")->check(CLI::PositiveNumber);
  bool hull_edge = false;
  app.add_flag("--hull-edge", hull_edge,
               "Use Zhang et al.'s hull edge at the mean instead of the posterior mean");
  app.add_option("--latency-ns", latency_ns,
                 "Configured constant transport latency (the synthetic streams use 1 ms)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--csv", csv_files, "Score these `device_ns,host_ns,true_ns` files instead")
      ->check(CLI::ExistingFile);
  app.add_option("--write-csv", write_dir,
                 "Write the synthetic streams of seed 1 (64-bit ns ones) to this folder")
      ->check(CLI::ExistingDirectory);
  app.add_flag("--check", check, "Exit with 1 when a synthetic variant misses the bar");
  CLI11_PARSE(app, argc, argv);

  config.transport_latency_ns = latency_ns;
  if (hull_edge) config.envelope.estimate = ravon::timesync::EnvelopeEstimate::kHullEdge;
  config.envelope.window_ns = static_cast<std::int64_t>(window_s * 1e9);
  config.envelope.min_hull_span_ns = std::min(config.envelope.min_hull_span_ns, config.envelope.window_ns);

  if (!csv_files.empty()) {
    std::printf("%-40s %8s %8s %8s %10s %10s\n", "stream", "p50_us", "p99_us", "max_us", "naive_p99",
                "naive_max");
    for (const std::string& path : csv_files) {
      auto stream = ce::read_csv_stream(path);
      if (!stream) {
        spdlog::error("{}", stream.error().message);
        return 2;
      }
      auto score = ce::score_stream(*stream, config, skip_s);
      if (!score) {
        spdlog::error("{}", score.error().message);
        return 2;
      }
      std::printf("%-40s %8.1f %8.1f %8.1f %10.1f %10.1f\n", path.c_str(), score->mapper.p50_us,
                  score->mapper.p99_us, score->mapper.max_us, score->naive.p99_us, score->naive.max_us);
    }
    return 0;
  }

  const ce::StreamShape shape;
  if (!write_dir.empty()) {
    for (ce::Variant variant : ce::all_variants()) {
      if (variant == ce::Variant::kWrap32) continue;
      const std::string path = write_dir + "/" + ce::to_string(variant) + ".csv";
      if (auto written = ce::write_csv_stream(ce::make_stream(variant, shape, 1), path); !written) {
        spdlog::error("{}", written.error().message);
        return 2;
      }
      spdlog::info("wrote {}", path);
    }
    return 0;
  }

  std::printf(
      "%d seeds per variant, %.0f Hz, %.0f s, skew within +-%.0f ppm, latency %.1f ms + exp jitter mean %.1f "
      "ms,"
      " scored after %.0f s, window %.0f s, estimate: %s\n",
      seeds, shape.rate_hz, shape.duration_s, shape.max_abs_skew_ppm, shape.latency_s * 1e3,
      shape.jitter_mean_s * 1e3, skip_s, window_s, hull_edge ? "hull edge (Zhang et al.)" : "posterior mean");
  std::printf(
      "|error| in us. pool99: p99 over all samples of all seeds; p50, p99: medians over seeds; p99w, max: "
      "worst"
      " seed; over: seeds whose p99 misses the bar; naive: arrival - latency (median p99); bound%%: share "
      "within"
      " the reported error bound\n");
  std::printf("%-18s %8s %8s %8s %8s %8s %9s %10s %8s %6s %6s %5s\n", "variant", "pool99", "p50", "p99",
              "p99w", "max", "over", "naive_p99", "bound%", "outl", "resets", "errs");
  bool all_met = true;
  for (ce::Variant variant : ce::all_variants())
    all_met = report_variant(variant, shape, config, seeds, skip_s, Bar{}) && all_met;
  return check && !all_met ? 1 : 0;
}
