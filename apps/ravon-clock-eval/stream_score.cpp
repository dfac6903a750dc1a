#include "stream_score.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ravon::clock_eval {

Percentiles percentiles_of(std::vector<double> values) {
  Percentiles out;
  if (values.empty()) return out;
  std::sort(values.begin(), values.end());
  auto at = [&](double q) {
    const auto index = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size()))) - 1;
    return values[std::min(index, values.size() - 1)];
  };
  out.p50_us = at(0.5);
  out.p99_us = at(0.99);
  out.max_us = values.back();
  return out;
}

double median_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0 : values[values.size() / 2];
}

double worst_of(const std::vector<double>& values) {
  return values.empty() ? 0 : *std::max_element(values.begin(), values.end());
}

namespace {

constexpr std::int64_t kRecoveryNs = 3'000'000'000;

ResetRecovery recovery_after(const ClockStream& stream, const std::vector<double>& abs_error_us,
                             std::size_t reset, std::size_t next_reset) {
  ResetRecovery out;
  std::size_t last_over_1ms = reset;
  std::size_t last_over_100us = reset;
  bool any_over_1ms = false;
  bool any_over_100us = false;
  for (std::size_t i = reset; i < next_reset; ++i) {
    if (abs_error_us[i] > 1000.0) {
      last_over_1ms = i;
      any_over_1ms = true;
    }
    if (abs_error_us[i] > 100.0) {
      last_over_100us = i;
      any_over_100us = true;
    }
  }
  const std::size_t first_1ms = any_over_1ms ? last_over_1ms + 1 : reset;
  const std::size_t first_100us = any_over_100us ? last_over_100us + 1 : reset;
  if (first_1ms < next_reset) out.samples_to_1ms = first_1ms - reset + 1;
  if (first_100us < next_reset) {
    out.samples_to_100us = first_100us - reset + 1;
    out.seconds_to_100us =
        static_cast<double>(stream.samples[first_100us].true_ns - stream.samples[reset].true_ns) * 1e-9;
  }
  return out;
}

}  // namespace

hal::Result<StreamScore> score_stream(const ClockStream& stream, const timesync::ClockMapperConfig& config,
                                      double skip_s) {
  auto mapper = timesync::ClockMapper::create(config);
  if (!mapper) return tl::unexpected(mapper.error());
  StreamScore score;
  std::vector<double> abs_error_us(stream.samples.size(), 0.0);
  std::vector<double> scored_mapper;
  std::vector<double> scored_naive;
  std::size_t covered = 0;
  std::vector<std::size_t> detected_resets;
  const std::int64_t first_true = stream.samples.front().true_ns;
  for (std::size_t i = 0; i < stream.samples.size(); ++i) {
    const ClockSample& s = stream.samples[i];
    auto mapped = mapper->update(s.device, s.arrival);
    if (!mapped) {
      ++score.errors_returned;
      abs_error_us[i] = std::numeric_limits<double>::infinity();
      continue;
    }
    if (mapped->has(timesync::MapFlag::kReset)) detected_resets.push_back(i);
    const double error_us = static_cast<double>(mapped->system.ns - s.true_ns) * 1e-3;
    abs_error_us[i] = std::abs(error_us);
    if (static_cast<double>(s.true_ns - first_true) * 1e-9 < skip_s) continue;
    scored_mapper.push_back(std::abs(error_us));
    const bool recovering =
        std::any_of(stream.reset_indices.begin(), stream.reset_indices.end(), [&](std::size_t r) {
          return i >= r && stream.samples[i].true_ns - stream.samples[r].true_ns < kRecoveryNs;
        });
    if (!recovering) score.steady_abs_error_us.push_back(std::abs(error_us));
    scored_naive.push_back(
        std::abs(static_cast<double>(s.arrival.ns - config.transport_latency_ns - s.true_ns)) * 1e-3);
    if (std::abs(error_us) * 1e3 <= static_cast<double>(mapped->error_bound_ns)) ++covered;
  }
  score.mapper = percentiles_of(scored_mapper);
  score.scored_abs_error_us = std::move(scored_mapper);
  score.naive = percentiles_of(scored_naive);
  score.bound_coverage =
      score.scored_abs_error_us.empty()
          ? 0
          : static_cast<double>(covered) / static_cast<double>(score.scored_abs_error_us.size());
  score.outliers = mapper->statistics().outliers;
  score.resets = mapper->statistics().resets;
  score.beyond_slope_limit = mapper->statistics().beyond_slope_limit;
  const std::vector<std::size_t>& resets =
      stream.reset_indices_are_truth ? stream.reset_indices : detected_resets;
  for (std::size_t r = 0; r < resets.size(); ++r) {
    const std::size_t next = r + 1 < resets.size() ? resets[r + 1] : stream.samples.size();
    score.recoveries.push_back(recovery_after(stream, abs_error_us, resets[r], next));
  }
  return score;
}

}  // namespace ravon::clock_eval
