#include "csv_report.hpp"

#include <cstdio>
#include <vector>

#include "stream_score.hpp"

namespace ravon::clock_eval {
namespace {

void print_recovery(const std::vector<ResetRecovery>& recoveries) {
  std::vector<double> samples_1ms, samples_100us, seconds_100us;
  unsigned long long never = 0;
  for (const ResetRecovery& r : recoveries) {
    if (!r.samples_to_1ms || !r.samples_to_100us) {
      ++never;
      continue;
    }
    samples_1ms.push_back(static_cast<double>(*r.samples_to_1ms));
    samples_100us.push_back(static_cast<double>(*r.samples_to_100us));
    seconds_100us.push_back(*r.seconds_to_100us);
  }
  if (samples_1ms.empty()) {
    std::printf("%40s recovery from %zu reset(s): never under 1 ms and 100 us\n", "", recoveries.size());
    return;
  }
  std::printf(
      "%40s recovery from %zu reset(s): to 1 ms in <= %.0f samples, to 100 us in <= %.0f samples"
      " (%.2f s) (worst reset); %llu never\n",
      "", recoveries.size(), worst_of(samples_1ms), worst_of(samples_100us), worst_of(seconds_100us), never);
}

}  // namespace

void print_csv_header() {
  std::printf("%-40s %8s %8s %8s %10s %10s %7s %8s %6s %6s %6s\n", "stream", "p50_us", "p99_us", "max_us",
              "naive_p99", "naive_max", "bound%", "unmapped", "outl", "resets", "beyond");
}

hal::Status report_csv_stream(const std::string& path, const CsvClock& clock,
                              const timesync::ClockMapperConfig& config, double skip_s) {
  auto stream = read_csv_stream(path, clock);
  if (!stream) return tl::unexpected(stream.error());
  auto score = score_stream(*stream, config, skip_s);
  if (!score) return tl::unexpected(score.error());
  std::printf("%-40s %8.1f %8.1f %8.1f %10.1f %10.1f %7.1f %8llu %6llu %6llu %6llu\n", path.c_str(),
              score->mapper.p50_us, score->mapper.p99_us, score->mapper.max_us, score->naive.p99_us,
              score->naive.max_us, score->bound_coverage * 100,
              static_cast<unsigned long long>(score->errors_returned),
              static_cast<unsigned long long>(score->outliers),
              static_cast<unsigned long long>(score->resets),
              static_cast<unsigned long long>(score->beyond_slope_limit));
  if (!score->recoveries.empty()) print_recovery(score->recoveries);
  if (score->beyond_slope_limit > 0) {
    std::printf(
        "%40s warning: %llu samples learnt with the skew beyond the slope limit of %.0f ppm; raise "
        "--slope-limit-ppm\n",
        "", static_cast<unsigned long long>(score->beyond_slope_limit), config.envelope.max_abs_slope * 1e6);
  }
  return {};
}

}  // namespace ravon::clock_eval
