#include "synthetic_report.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "stream_score.hpp"

namespace ravon::clock_eval {

void print_synthetic_header(const SyntheticRun& run) {
  const StreamShape& shape = run.shape;
  const timesync::LowerEnvelopeConfig& envelope = run.config.envelope;
  const std::string skew = shape.skew_ppm ? fmt::format("skew {:.0f} ppm", *shape.skew_ppm)
                                          : fmt::format("skew within +-{:.0f} ppm", shape.max_abs_skew_ppm);
  std::printf(
      "%d seeds per variant, %.0f Hz (pan-tilt %.0f Hz), %.0f s, %s, latency %.1f ms + exp jitter mean %.1f "
      "ms, scored after %.0f s, window %.0f s, slope limit %.0f ppm, estimate: %s\n",
      run.seeds, shape.rate_hz, shape.pan_tilt_rate_hz, shape.duration_s, skew.c_str(), shape.latency_s * 1e3,
      shape.jitter_mean_s * 1e3, run.skip_s, static_cast<double>(envelope.window_ns) * 1e-9,
      envelope.max_abs_slope * 1e6,
      envelope.estimate == timesync::EnvelopeEstimate::kHullEdge ? "hull edge (Zhang et al.)"
                                                                 : "posterior mean");
  std::printf(
      "|error| in us. pool99: p99 over all samples of all seeds; p50, p99: medians over seeds; p99w, max: "
      "worst seed; over: seeds whose p99 misses the bar; naive: arrival - latency (median p99); bound%%: "
      "share "
      "within the reported error bound; unmapped: samples the mapper refused; beyond: samples learnt while "
      "the "
      "skew lay beyond the slope limit\n");
  std::printf("%-20s %8s %8s %8s %8s %8s %9s %10s %8s %6s %6s %8s %6s\n", "variant", "pool99", "p50", "p99",
              "p99w", "max", "over", "naive_p99", "bound%", "outl", "resets", "unmapped", "beyond");
}

bool report_variant(Variant variant, const SyntheticRun& run, const Bar& bar) {
  std::vector<double> p50, p99, max, naive_p99, coverage, samples_1ms, samples_100us, seconds_100us, pooled,
      steady;
  std::uint64_t errors = 0, outliers = 0, resets = 0, beyond = 0, unrecovered = 0;
  for (int seed = 1; seed <= run.seeds; ++seed) {
    const ClockStream stream = make_stream(variant, run.shape, static_cast<std::uint64_t>(seed));
    auto score = score_stream(stream, run.config, run.skip_s);
    if (!score) {
      spdlog::error("{}: {}", hal::to_string(score.error().code), score.error().message);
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
    beyond += score->beyond_slope_limit;
    for (const ResetRecovery& r : score->recoveries) {
      if (!r.samples_to_1ms || !r.samples_to_100us) {
        ++unrecovered;
        continue;
      }
      samples_1ms.push_back(static_cast<double>(*r.samples_to_1ms));
      samples_100us.push_back(static_cast<double>(*r.samples_to_100us));
      seconds_100us.push_back(*r.seconds_to_100us);
    }
  }
  const double p99_bar = variant == Variant::kDrift ? bar.p99_drift_us : bar.p99_constant_us;
  const auto seeds_over = std::count_if(p99.begin(), p99.end(), [&](double v) { return v > p99_bar; });
  std::printf("%-20s %8.1f %8.1f %8.1f %8.1f %8.1f %5lld/%-3d %10.0f %8.1f %6llu %6llu %8llu %6llu",
              to_string(variant).c_str(), percentiles_of(pooled).p99_us, median_of(p50), median_of(p99),
              worst_of(p99), worst_of(max), static_cast<long long>(seeds_over), run.seeds,
              median_of(naive_p99), median_of(coverage), static_cast<unsigned long long>(outliers),
              static_cast<unsigned long long>(resets), static_cast<unsigned long long>(errors),
              static_cast<unsigned long long>(beyond));
  // The bar is read on the pooled p99 (all samples of all seeds); the per-seed spread is printed beside it.
  bool met = percentiles_of(pooled).p99_us <= p99_bar && errors == 0;
  if (variant == Variant::kReset) {
    const auto slow = std::count_if(seconds_100us.begin(), seconds_100us.end(),
                                    [&](double v) { return v > bar.reset_seconds_to_100us; });
    const double steady_p99 = percentiles_of(steady).p99_us;
    std::printf(
        "\n%20s reset: to 1 ms in <= %.0f samples, to 100 us in <= %.0f samples (worst seed); to 100 us in "
        "%.2f s median, %.2f s worst, %lld/%d seeds over %.0f s, %llu never; pool99 outside the 3 s after "
        "the "
        "reset %.1f",
        "", worst_of(samples_1ms), worst_of(samples_100us), median_of(seconds_100us), worst_of(seconds_100us),
        static_cast<long long>(slow), run.seeds, bar.reset_seconds_to_100us,
        static_cast<unsigned long long>(unrecovered), steady_p99);
    met = errors == 0 && steady_p99 <= bar.p99_constant_us && unrecovered == 0 &&
          worst_of(samples_1ms) <= static_cast<double>(bar.reset_samples_to_1ms) &&
          median_of(seconds_100us) <= bar.reset_seconds_to_100us;
  }
  std::printf("%s%s\n", met ? "" : "   [bar missed]", beyond > 0 ? "   [skew beyond the slope limit]" : "");
  return met;
}

}  // namespace ravon::clock_eval
