#pragma once
// Wheel odometry DERIVED from a ground-truth trajectory, for datasets that have none (KITTI odometry).
// The real motion is made planar and given the errors of a real wheel-odometry unit, so the filter meets a
// prediction as imperfect as on a vehicle. See README.md in this folder for the model.
//
// The vehicle frame is x forward, y left, z up, its origin at the left camera (no lever arm): KITTI's
// camera frame (x right, y down, z forward) turned by kitti_body_from_left(). The plane is the vehicle's at
// the first ground-truth pose.
//
// Samples come at rate_hz on the odometry's clock, starting at the first ground-truth time. The sample
// stamped s describes the vehicle at s - time_offset (the odometry lags the cameras). Each sample's true
// planar increment becomes a measured one:
//   - distance: the cumulative path, scaled by (1 + scale_error) (a wrong wheel radius), then truncated to
//     whole encoder ticks of tick_m; the increment keeps the true direction of travel;
//   - yaw: the true yaw increment plus yaw-rate noise, N(0, yaw_rate_sigma_rad_s) per sample, times dt.
// The measured increments are chained into the odometry's planar pose. With every error zero, a delta
// between two sample stamps is exactly the planar part of the true motion.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "hal/geometry.hpp"
#include "hal/result.hpp"
#include "vo/odometry_delta.hpp"

namespace ravon::kitti_filter {

struct DerivedOdometryOptions {
  std::uint64_t seed = 1;
  double scale_error = 0.02;           // measured distance = (1 + scale_error) x true distance
  double yaw_rate_sigma_rad_s = 0.02;  // white noise on each sample's yaw rate
  double tick_m = 0.002;  // wheel travel per encoder tick (~1000 ticks on a 0.32 m wheel); 0: none
  double rate_hz = 100;
  // The odometry clock's lag behind the cameras; unset: drawn from the seed, uniform in [min, max].
  std::optional<double> time_offset_s;
  double min_time_offset_s = 0.005;
  double max_time_offset_s = 0.020;
};

// The left camera's pose on the vehicle: vehicle x = camera z, vehicle y = -camera x, vehicle z = -camera y.
hal::RigidTransform kitti_body_from_left();

class DerivedOdometry {
 public:
  // `truth`: world_from_left-camera poses in KITTI's camera convention, at least two, times increasing.
  static hal::Result<DerivedOdometry> create(const std::vector<hal::StampedPose>& truth,
                                             const DerivedOdometryOptions& options = {});

  // The odometry's planar pose at a stamp on its own clock, interpolated between samples.
  hal::Pose2 pose_at(std::int64_t stamp_ns) const;
  // The vehicle at to_ns seen from the vehicle at from_ns (both stamps of the cameras' clock, which the
  // odometry shares up to its unknown offset), with a covariance that matches the error model.
  hal::Result<vo::OdometryDelta> delta(std::int64_t from_ns, std::int64_t to_ns) const;

  double time_offset_s() const { return offset_s_; }
  const DerivedOdometryOptions& options() const { return options_; }

 private:
  DerivedOdometry(const DerivedOdometryOptions& options, double offset_s)
      : options_(options), offset_s_(offset_s) {}
  // Index and fraction of a stamp between samples, clamped to the samples.
  std::pair<std::size_t, double> locate(std::int64_t stamp_ns) const;
  double distance_at(std::int64_t stamp_ns) const;
  // The samples that span the rate estimate at a stamp.
  std::pair<std::size_t, std::size_t> rate_window(std::int64_t stamp_ns) const;
  double speed_at(std::int64_t stamp_ns) const;
  double yaw_rate_at(std::int64_t stamp_ns) const;

  DerivedOdometryOptions options_;
  double offset_s_ = 0;
  std::int64_t first_ns_ = 0;
  std::int64_t dt_ns_ = 0;
  std::vector<hal::Pose2> poses_;   // per sample; yaw unwrapped
  std::vector<double> distance_m_;  // measured signed path per sample
};

}  // namespace ravon::kitti_filter
