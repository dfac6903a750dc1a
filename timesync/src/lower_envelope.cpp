#include "timesync/lower_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ravon::timesync {
namespace {

// The error bound while too few points exist to tell how delayed they are.
constexpr double kUnknownHeightNs = 1e9;

}  // namespace

LowerEnvelope::LowerEnvelope(const LowerEnvelopeConfig& config)
    : config_(config), ring_(std::max<std::size_t>(config.capacity, 2)) {
  hull_.reserve(ring_.size());
}

void LowerEnvelope::clear(double held_slope, bool slope_known) {
  head_ = 0;
  count_ = 0;
  held_slope_ = std::clamp(held_slope, -config_.max_abs_slope, config_.max_abs_slope);
  slope_known_ = slope_known;
  slope_from_hull_ = false;
  slope_beyond_limit_ = false;
  slope_ = held_slope_;
  line_y_ = 0;
  line_x_ = 0;
  lowest_expected_ = 0;
}

std::int64_t LowerEnvelope::span_ns() const {
  return count_ < 2 ? 0 : at(count_ - 1).x - at(0).x;
}

void LowerEnvelope::add(std::int64_t x, std::int64_t y) {
  if (count_ > 0 && x - at(count_ - 1).x < config_.merge_ns) {
    Point& last = at(count_ - 1);
    if (y <= last.y) last = Point{x, y};
  } else {
    if (count_ == ring_.size()) {
      head_ = (head_ + 1) % ring_.size();
      --count_;
    }
    at(count_) = Point{x, y};
    ++count_;
  }
  while (count_ > 1 && at(0).x < x - config_.window_ns) {
    head_ = (head_ + 1) % ring_.size();
    --count_;
  }
  refit();
}

void LowerEnvelope::refit() {
  const bool hold = slope_known_ && span_ns() < config_.min_hull_span_ns;
  slope_from_hull_ = !hold && count_ >= 2 && fit_hull();
  slope_beyond_limit_ = !hold && count_ >= 2 && !slope_from_hull_ && span_ns() >= config_.min_hull_span_ns;
  if (!slope_from_hull_) {
    fit_held_slope(slope_known_ ? held_slope_ : 0.0);
    if (config_.estimate == EnvelopeEstimate::kPosteriorMean && count_ > 1) {
      // With the slope fixed, the offset's posterior is the lowest point minus an exponential of mean
      // (mean delay) / n.
      double height_sum = 0;
      for (std::size_t i = 0; i < count_; ++i) height_sum += static_cast<double>(at(i).y) - evaluate(at(i).x);
      const double n = static_cast<double>(count_);
      line_y_ -= height_sum / ((n - 1.0) * n);
    }
  }
  if (slope_from_hull_ && span_ns() >= config_.min_hull_span_ns) {
    // A skew from a long enough hull is held over a later re-initialisation.
    held_slope_ = slope_;
    slope_known_ = true;
  }

  double height_sum = 0;
  for (std::size_t i = 0; i < count_; ++i) height_sum += static_cast<double>(at(i).y) - evaluate(at(i).x);
  // The points the line passes through sit at height 0 by construction; the others carry the information.
  const std::size_t defining = slope_from_hull_ ? 2 : 1;
  const double n = static_cast<double>(count_);
  lowest_expected_ =
      count_ > defining ? height_sum / (n * static_cast<double>(count_ - defining)) : kUnknownHeightNs;
  if (slope_from_hull_) {
    // Two points, each about `lowest_expected_` above the truth, an edge apart: the slope is that uncertain.
    slope_uncertainty_ = 2.0 * lowest_expected_ / hull_edge_ns_;
  } else {
    slope_uncertainty_ = slope_known_ ? config_.held_slope_uncertainty : config_.max_abs_slope;
  }
}

void LowerEnvelope::fit_held_slope(double slope) {
  slope_ = slope;
  line_x_ = at(0).x;
  line_y_ = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < count_; ++i) {
    const Point& p = at(i);
    line_y_ = std::min(line_y_, static_cast<double>(p.y) - slope * static_cast<double>(p.x - line_x_));
  }
}

bool LowerEnvelope::fit_hull() {
  // Andrew's monotone chain, lower half; the window is already ordered by x.
  hull_.clear();
  const Point origin = at(0);
  auto cross = [&](std::size_t o, std::size_t a, std::size_t b) {
    const Point &po = at(o), &pa = at(a), &pb = at(b);
    return static_cast<double>(pa.x - po.x) * static_cast<double>(pb.y - po.y) -
           static_cast<double>(pa.y - po.y) * static_cast<double>(pb.x - po.x);
  };
  double mean_x = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    mean_x += static_cast<double>(at(i).x - origin.x);
    while (hull_.size() >= 2 && cross(hull_[hull_.size() - 2], hull_.back(), i) <= 0) hull_.pop_back();
    hull_.push_back(i);
  }
  mean_x = mean_x / static_cast<double>(count_) + static_cast<double>(origin.x);

  std::size_t edge = 0;
  while (edge + 2 < hull_.size() && static_cast<double>(at(hull_[edge + 1]).x) < mean_x) ++edge;
  const Point& a = at(hull_[edge]);
  const Point& b = at(hull_[edge + 1]);
  const double slope = static_cast<double>(b.y - a.y) / static_cast<double>(b.x - a.x);
  if (std::abs(slope) > config_.max_abs_slope) return false;
  slope_ = slope;
  hull_edge_ns_ = static_cast<double>(b.x - a.x);
  line_x_ = static_cast<std::int64_t>(std::llround(mean_x));
  line_y_ = static_cast<double>(a.y) + slope * static_cast<double>(line_x_ - a.x);
  if (config_.estimate == EnvelopeEstimate::kPosteriorMean && count_ > 2) fit_posterior_mean();
  return true;
}

void LowerEnvelope::fit_posterior_mean() {
  // Delays exponential with rate lambda, flat prior on (offset, slope): the posterior is exp(lambda*n*v) over
  // the feasible lines, v being the line's value at the mean x. Writing v <= U(b) = min_k (y_k - b (x_k -
  // mean)) over the hull vertices k, the slope's marginal is exp(lambda*n*U(b)), piecewise exponential
  // between the hull's edge slopes, and v given b is U(b) minus an exponential of mean 1/(lambda*n).
  // Integrate it exactly.
  double height_sum = 0;
  for (std::size_t i = 0; i < count_; ++i) height_sum += static_cast<double>(at(i).y) - evaluate(at(i).x);
  if (!(height_sum > 0)) return;
  const double n = static_cast<double>(count_);
  const double lambda_n = n * (n - 2.0) / height_sum;
  const double mean_x = static_cast<double>(line_x_);
  const double limit = config_.max_abs_slope;
  const std::size_t m = hull_.size();
  auto vertex_x = [&](std::size_t k) { return static_cast<double>(at(hull_[k]).x) - mean_x; };
  auto vertex_y = [&](std::size_t k) { return static_cast<double>(at(hull_[k]).y); };
  auto edge_slope = [&](std::size_t k) {
    return (vertex_y(k + 1) - vertex_y(k)) / (vertex_x(k + 1) - vertex_x(k));
  };
  auto segment = [&](std::size_t k, double& low, double& high) {
    low = k == 0 ? -limit : std::max(edge_slope(k - 1), -limit);
    high = k + 1 == m ? limit : std::min(edge_slope(k), limit);
    return high > low;
  };
  double u_max = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < m; ++k) {
    double low = 0;
    double high = 0;
    if (!segment(k, low, high)) continue;
    u_max = std::max({u_max, vertex_y(k) - low * vertex_x(k), vertex_y(k) - high * vertex_x(k)});
  }
  double mass = 0;
  double slope_moment = 0;
  double z_moment = 0;  // z = lambda*n*(U - u_max) <= 0
  for (std::size_t k = 0; k < m; ++k) {
    double low = 0;
    double high = 0;
    if (!segment(k, low, high)) continue;
    const double z_low = lambda_n * (vertex_y(k) - low * vertex_x(k) - u_max);
    const double g = -lambda_n * vertex_x(k);
    const double w = high - low;
    if (z_low < -700 && z_low + g * w < -700) continue;
    const double e_low = std::exp(z_low);
    double i0 = 0;
    double it = 0;  // integral of (b - low) * exp(z) over the segment
    if (std::abs(g * w) < 1e-6) {
      i0 = e_low * w * (1.0 + g * w / 2);
      it = e_low * w * w * (0.5 + g * w / 3);
    } else {
      const double e_high = std::exp(z_low + g * w);
      i0 = (e_high - e_low) / g;
      it = (w * e_high - i0) / g;
    }
    mass += i0;
    slope_moment += low * i0 + it;
    z_moment += z_low * i0 + g * it;
  }
  if (!(mass > 0)) return;
  slope_ = slope_moment / mass;
  line_y_ = u_max + (z_moment / mass - 1.0) / lambda_n;
}

double LowerEnvelope::error_bound(std::int64_t x) const {
  return 3.0 * lowest_expected_ + slope_uncertainty_ * std::abs(static_cast<double>(x - line_x_));
}

}  // namespace ravon::timesync
