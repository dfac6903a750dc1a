#pragma once
// Trajectory error metrics (DESIGN.md, Metrics). Both trajectories are re-anchored to start at the
// identity before comparing; pose i of one is compared with pose i of the other.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace ravon::eval {

using Trajectory = std::vector<Eigen::Isometry3d>;

struct RelativeError {
  int pairs = 0;
  double translation_m = 0;        // mean translational error per pair
  double translation_percent = 0;  // mean, relative to the true distance of the pair
  double rotation_deg = 0;
};

struct SegmentError {  // the KITTI benchmark's 100-800 m segments
  int segments = 0;
  double translation_percent = 0;
  double rotation_deg_per_m = 0;
};

struct TrajectoryMetrics {
  int frames = 0;
  double path_length_m = 0;
  double end_drift_m = 0;
  double end_drift_percent = 0;
  double ate_rmse_m = 0;
  double mean_deviation_m = 0;
  RelativeError rpe1, rpe10;
  std::optional<SegmentError> kitti_segments;  // only when the run holds a 100 m segment
};

// The error of one motion against the true one: truth^-1 * estimate, as the relative errors take it.
struct MotionError {
  double translation_m = 0;
  double rotation_deg = 0;
};
MotionError motion_error(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth);

// Compares the first min(size) poses. Needs at least two.
TrajectoryMetrics evaluate(const Trajectory& estimate, const Trajectory& truth);

RelativeError relative_error(const Trajectory& estimate, const Trajectory& truth, int step);

// Each pose's error against the truth's, both anchored at their first pose: what the ATE averages.
std::vector<MotionError> pose_errors(const Trajectory& estimate, const Trajectory& truth);

// The KITTI segment metric at one length: the mean over the segments of that length that start at every
// tenth pose, as KITTI's development kit takes them.
struct SegmentLengthError {
  double length_m = 0;
  int segments = 0;
  double translation_percent = 0;
  double rotation_deg_per_m = 0;
};
// One entry per length of `lengths_m` that the run holds a segment of, in their order.
std::vector<SegmentLengthError> segment_errors(const Trajectory& estimate, const Trajectory& truth,
                                               const std::vector<double>& lengths_m);

// The KITTI benchmark's lengths, 100, 200 .. 800 m, for a path of at least 100 m; for a shorter one 10, 20
// .. 80 % of it.
std::vector<double> segment_lengths(double path_length_m);

}  // namespace ravon::eval
