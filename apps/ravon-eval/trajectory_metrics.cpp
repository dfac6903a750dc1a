#include "trajectory_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace ravon::eval {
namespace {

Trajectory anchored(const Trajectory& t, std::size_t n) {
  Trajectory out(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
  const Eigen::Isometry3d first_inverse = out.front().inverse();
  for (auto& pose : out) pose = first_inverse * pose;
  return out;
}

double angle_deg(const Eigen::Matrix3d& r) {
  return std::acos(std::clamp((r.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

std::optional<SegmentError> kitti_segments(const Trajectory& est, const Trajectory& gt) {
  SegmentError e;
  const std::vector<double> kitti_lengths = segment_lengths(100);  // 100 .. 800 m
  for (const SegmentLengthError& at_length : segment_errors(est, gt, kitti_lengths)) {
    e.translation_percent += at_length.translation_percent * at_length.segments;
    e.rotation_deg_per_m += at_length.rotation_deg_per_m * at_length.segments;
    e.segments += at_length.segments;
  }
  if (e.segments == 0) return std::nullopt;
  e.translation_percent /= e.segments;
  e.rotation_deg_per_m /= e.segments;
  return e;
}

}  // namespace

MotionError motion_error(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  const Eigen::Isometry3d error = truth.inverse() * estimate;
  return {error.translation().norm(), angle_deg(error.linear())};
}

RelativeError relative_error(const Trajectory& est, const Trajectory& gt, int step) {
  RelativeError e;
  const std::size_t n = std::min(est.size(), gt.size());
  const auto s = static_cast<std::size_t>(step);
  for (std::size_t i = 0; i + s < n; ++i) {
    const Eigen::Isometry3d truth = gt[i].inverse() * gt[i + s];
    const MotionError error = motion_error(est[i].inverse() * est[i + s], truth);
    e.translation_m += error.translation_m;
    e.translation_percent += error.translation_m / std::max(truth.translation().norm(), 1e-9) * 100.0;
    e.rotation_deg += error.rotation_deg;
    ++e.pairs;
  }
  if (e.pairs > 0) {
    e.translation_m /= e.pairs;
    e.translation_percent /= e.pairs;
    e.rotation_deg /= e.pairs;
  }
  return e;
}

std::vector<MotionError> pose_errors(const Trajectory& estimate, const Trajectory& truth) {
  const std::size_t n = std::min(estimate.size(), truth.size());
  if (n == 0) return {};
  const Trajectory est = anchored(estimate, n), gt = anchored(truth, n);
  std::vector<MotionError> errors;
  errors.reserve(n);
  for (std::size_t i = 0; i < n; ++i) errors.push_back(motion_error(est[i], gt[i]));
  return errors;
}

std::vector<SegmentLengthError> segment_errors(const Trajectory& est, const Trajectory& gt,
                                               const std::vector<double>& lengths_m) {
  const std::size_t n = std::min(est.size(), gt.size());
  std::vector<double> distance(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    distance[i] = distance[i - 1] + (gt[i].translation() - gt[i - 1].translation()).norm();
  }
  std::vector<SegmentLengthError> errors;
  for (const double length : lengths_m) {
    if (length <= 0) continue;
    SegmentLengthError e{.length_m = length};
    for (std::size_t first = 0; first < n; first += 10) {
      const auto last_it = std::lower_bound(distance.begin() + static_cast<std::ptrdiff_t>(first),
                                            distance.end(), distance[first] + length);
      if (last_it == distance.end()) continue;
      const auto last = static_cast<std::size_t>(last_it - distance.begin());
      const Eigen::Isometry3d error =
          (gt[first].inverse() * gt[last]).inverse() * (est[first].inverse() * est[last]);
      e.translation_percent += error.translation().norm() / length * 100.0;
      e.rotation_deg_per_m += angle_deg(error.linear()) / length;
      ++e.segments;
    }
    if (e.segments == 0) continue;
    e.translation_percent /= e.segments;
    e.rotation_deg_per_m /= e.segments;
    errors.push_back(e);
  }
  return errors;
}

std::vector<double> segment_lengths(double path_length_m) {
  const double unit = path_length_m >= 100 ? 100 : path_length_m / 10;
  std::vector<double> lengths;
  for (int k = 1; k <= 8; ++k) lengths.push_back(k * unit);
  return lengths;
}

TrajectoryMetrics evaluate(const Trajectory& estimate, const Trajectory& truth) {
  TrajectoryMetrics m;
  const std::size_t n = std::min(estimate.size(), truth.size());
  if (n < 2) return m;
  const Trajectory est = anchored(estimate, n), gt = anchored(truth, n);
  m.frames = static_cast<int>(n);
  double sum_sq = 0, sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) m.path_length_m += (gt[i].translation() - gt[i - 1].translation()).norm();
    const double d = (est[i].translation() - gt[i].translation()).norm();
    sum_sq += d * d;
    sum += d;
  }
  m.ate_rmse_m = std::sqrt(sum_sq / static_cast<double>(n));
  m.mean_deviation_m = sum / static_cast<double>(n);
  m.end_drift_m = (est.back().translation() - gt.back().translation()).norm();
  m.end_drift_percent = m.path_length_m > 0 ? 100.0 * m.end_drift_m / m.path_length_m : 0.0;
  m.rpe1 = relative_error(est, gt, 1);
  m.rpe10 = relative_error(est, gt, 10);
  m.kitti_segments = kitti_segments(est, gt);
  return m;
}

}  // namespace ravon::eval
