#include "synthetic_stream.hpp"

#include <cmath>
#include <random>

namespace ravon::clock_eval {

std::vector<Variant> all_variants() {
  return {Variant::kConstantSkew, Variant::kOutliers, Variant::kWrap32,
          Variant::kReset,        Variant::kDrift,    Variant::kPanTilt};
}

std::string to_string(Variant variant) {
  switch (variant) {
    case Variant::kConstantSkew:
      return "constant-skew";
    case Variant::kOutliers:
      return "outliers-1pct-50ms";
    case Variant::kWrap32:
      return "wrap-32bit-us";
    case Variant::kReset:
      return "device-reset";
    case Variant::kDrift:
      return "skew-drift-20ppm";
    case Variant::kPanTilt:
      return "pan-tilt-100hz-us32";
  }
  return "unknown";
}

ClockStream make_stream(Variant variant, const StreamShape& shape, std::uint64_t seed) {
  std::mt19937_64 random(seed * 7919 + static_cast<std::uint64_t>(variant));
  std::uniform_real_distribution<double> skew_draw(-shape.max_abs_skew_ppm, shape.max_abs_skew_ppm);
  std::exponential_distribution<double> jitter(1.0 / shape.jitter_mean_s);
  std::bernoulli_distribution outlier(variant == Variant::kOutliers ? shape.outlier_share : 0.0);
  std::uniform_real_distribution<double> boot_draw(100.0, 1000.0);
  constexpr double kUs32RangeS = 4294.967296;
  std::uniform_real_distribution<double> free_running_draw(0.0, kUs32RangeS);

  const double drawn_skew_ppm = skew_draw(random);
  const double skew = shape.skew_ppm.value_or(drawn_skew_ppm) * 1e-6;
  const double drift_rate = variant == Variant::kDrift ? shape.drift_ppm * 1e-6 / shape.duration_s : 0.0;
  const std::int64_t start_ns = 1'765'000'000'000'000'000;  // an arbitrary wall-clock instant
  const bool us32 = variant == Variant::kWrap32 || variant == Variant::kPanTilt;
  const double rate_hz = variant == Variant::kPanTilt ? shape.pan_tilt_rate_hz : shape.rate_hz;
  // Seconds the device has been up when the stream starts; the wrap variant starts just before the wrap, the
  // pan/tilt unit's free-running counter anywhere in its range.
  double device_at_start_s = variant == Variant::kWrap32    ? kUs32RangeS - shape.wrap_at_s
                             : variant == Variant::kPanTilt ? free_running_draw(random)
                                                            : boot_draw(random);
  double device_epoch_t = 0;  // true time (s into the stream) at which device_at_start_s held

  ClockStream stream;
  stream.name = to_string(variant);
  stream.reset_indices_are_truth = true;
  const auto count = static_cast<std::size_t>(rate_hz * shape.duration_s);
  for (std::size_t i = 0; i < count; ++i) {
    const double t = static_cast<double>(i) / rate_hz;
    if (variant == Variant::kReset && t >= shape.reset_at_s && device_epoch_t == 0) {
      stream.reset_indices.push_back(i);
      device_epoch_t = t;
      device_at_start_s = 0.05;  // the device came back up 50 ms before this sample
    }
    const double tau = t - device_epoch_t;
    const double device_s = device_at_start_s + tau * (1.0 + skew) + 0.5 * drift_rate * tau * tau;
    ClockSample sample;
    sample.true_ns = start_ns + std::llround(t * 1e9);
    double delay_s = shape.latency_s + jitter(random);
    if (outlier(random)) delay_s += shape.outlier_delay_s;
    sample.arrival.ns = sample.true_ns + std::llround(delay_s * 1e9);
    if (us32) {
      sample.device = hal::DeviceTime{static_cast<std::uint64_t>(std::floor(device_s * 1e6)) & 0xFFFF'FFFFULL,
                                      1'000'000, 32};
    } else {
      sample.device =
          hal::DeviceTime{static_cast<std::uint64_t>(std::llround(device_s * 1e9)), 1'000'000'000, 64};
    }
    stream.samples.push_back(sample);
  }
  return stream;
}

}  // namespace ravon::clock_eval
