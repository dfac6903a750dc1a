#pragma once
// The true drive of a scenario: the vehicle's pose over true time (ns from the scenario start), on the
// terrain. The vehicle frame is x forward, y left, z up with its origin on the ground midway between the
// wheels; its attitude follows the ground under the four wheels. The path is planned for a reference point
// with no lateral velocity: the vehicle origin for four-wheel and skid steering, the rear axle centre for
// Ackermann.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "mocks/sim/config.hpp"
#include "mocks/sim/terrain.hpp"

namespace ravon::mocks::sim {

struct VehicleState {
  std::int64_t t_ns = 0;
  Eigen::Isometry3d world_from_vehicle = Eigen::Isometry3d::Identity();
  double speed_mps = 0;         // ground speed of the reference point, along the ground (not projected)
  double planar_speed_mps = 0;  // the same, projected onto the world's x-y plane
  double yaw_rate_rps = 0;
  double curvature = 0;      // 1/m of the reference point's path, left positive (defined when standing too)
  double path_length_m = 0;  // ground distance of the reference point since the start
  // Wheel surface speed = speed_mps / (1 - slip) + spin_mps: slip > 0 makes the wheels turn faster than the
  // ground passes; spin_mps is wheel speed with the vehicle stuck.
  double slip = 0;
  double spin_mps = 0;
};

class Trajectory {
 public:
  static constexpr std::int64_t kStepNs = 1'000'000;  // integration step and sample spacing

  Trajectory(Scenario scenario, const WheelConfig& wheels, const Terrain& terrain);

  // The state at true time t (clamped to [0, duration]), interpolated between 1 ms samples.
  VehicleState at(std::int64_t t_ns) const;
  std::int64_t duration_ns() const { return static_cast<std::int64_t>(samples_.size() - 1) * kStepNs; }
  double path_length_m() const { return samples_.back().path_length_m; }
  // The reference point's x in the vehicle frame (0, or -wheelbase/2 for Ackermann).
  double reference_x_m() const { return reference_x_m_; }

 private:
  struct Sample {
    double x, y, yaw;  // planar pose of the reference point
    double speed, planar_speed, yaw_rate, curvature, path_length_m, slip, spin;
  };
  Eigen::Isometry3d pose_on_ground(double x, double y, double yaw) const;

  Terrain terrain_;
  double reference_x_m_;
  double wheelbase_m_;
  double track_m_;
  std::vector<Sample> samples_;
};

}  // namespace ravon::mocks::sim
