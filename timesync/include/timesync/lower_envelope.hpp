#pragma once
// The one-way clock estimator of Zhang, Liu and Xia (INFOCOM 2002), over a sliding window.
//
// Each sample is a point (x, y): x = device time, y = arrival time - device time, both in ns relative to an
// origin. A transport delay is never negative, so every point lies on or above the true line
// y = offset + skew * x. Zhang et al.'s estimate is the line that lies below every point and is highest at
// the mean x of the window: the solution of their linear programme, an edge of the lower convex hull, and
// the maximum-likelihood line when delays are exponential. By default (EnvelopeEstimate::kPosteriorMean)
// the mapper takes instead the posterior mean over all lines below the points under that same model (flat
// prior, the delays' mean estimated from the window); it is integrated in closed form between the hull's
// edge slopes and has markedly fewer large errors (ravon-clock-eval --hull-edge compares the two). Keeping
// only the last `window_ns` of samples lets the estimate follow a skew that drifts.
//
// While the window spans less than `min_hull_span_ns` and a skew is known from before (a device that
// rebooted keeps its oscillator), the skew is held and only the offset is estimated: the highest line of
// that slope below every point. That recovers within a few samples instead of waiting for a new hull.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ravon::timesync {

enum class EnvelopeEstimate {
  kHullEdge,       // Zhang et al.: the hull edge spanning the mean x (the maximum-likelihood line)
  kPosteriorMean,  // the posterior mean over all lines below the points, for exponential delays
};

struct LowerEnvelopeConfig {
  std::int64_t window_ns = 30'000'000'000;
  std::size_t capacity = 2048;  // points kept at most; the oldest go first when full
  // Samples closer than this in device time share one point (their lowest), so a fast stream (a 1 kHz DSP)
  // costs no more than a slow one.
  std::int64_t merge_ns = 20'000'000;
  std::int64_t min_hull_span_ns = 10'000'000'000;
  EnvelopeEstimate estimate = EnvelopeEstimate::kPosteriorMean;
  // The largest |skew| the fit accepts. A hull beyond it is refused (the fit falls back to a held or zero
  // slope, and the error grows with the skew), so a device outside it must raise it.
  double max_abs_slope = 500e-6;
  double held_slope_uncertainty = 2e-6;  // of a skew carried over a re-initialisation
};

class LowerEnvelope {
 public:
  explicit LowerEnvelope(const LowerEnvelopeConfig& config);

  // Drop every point. A known slope is held until the window spans min_hull_span_ns again.
  void clear(double held_slope, bool slope_known);
  // Add a point; x must not be less than the last point's x.
  void add(std::int64_t x, std::int64_t y);

  bool empty() const { return count_ == 0; }
  std::size_t size() const { return count_; }
  std::int64_t span_ns() const;
  std::int64_t last_x() const { return at(count_ - 1).x; }
  // True while the slope comes from the hull, false while a held (or zero) slope is used.
  bool slope_from_hull() const { return slope_from_hull_; }
  bool slope_known() const { return slope_known_; }
  // True when the last refit refused the hull's slope as beyond max_abs_slope over a window spanning at
  // least min_hull_span_ns (a shorter hull's slope is mostly jitter).
  bool slope_beyond_limit() const { return slope_beyond_limit_; }

  double evaluate(std::int64_t x) const { return line_y_ + slope_ * static_cast<double>(x - line_x_); }
  double slope() const { return slope_; }
  // An estimate of |estimate - truth| at x, in ns: how far above the truth the lowest points are likely to
  // sit (for exponential delays the lowest of n sits at mean/n), grown with the distance from where the line
  // was fitted by the slope's uncertainty.
  double error_bound(std::int64_t x) const;

 private:
  struct Point {
    std::int64_t x;
    std::int64_t y;
  };
  const Point& at(std::size_t i) const { return ring_[(head_ + i) % ring_.size()]; }
  Point& at(std::size_t i) { return ring_[(head_ + i) % ring_.size()]; }
  void refit();
  void fit_held_slope(double slope);
  bool fit_hull();
  void fit_posterior_mean();

  LowerEnvelopeConfig config_;
  std::vector<Point> ring_;
  std::vector<std::size_t> hull_;  // indices into the window, reused between refits
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  double held_slope_ = 0;
  bool slope_known_ = false;
  bool slope_from_hull_ = false;
  bool slope_beyond_limit_ = false;
  double slope_ = 0;
  double line_y_ = 0;
  std::int64_t line_x_ = 0;
  double lowest_expected_ = 0;  // mean height of the points above the line, divided by their number
  double slope_uncertainty_ = 0;
  double hull_edge_ns_ = 1;
};

}  // namespace ravon::timesync
