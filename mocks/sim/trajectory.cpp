#include "mocks/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

namespace ravon::mocks::sim {
namespace {

// A stretch of a drive: speed and curvature ramp linearly from the previous stretch's end values.
struct Segment {
  double duration_s;
  double end_speed_mps;
  double end_curvature;  // 1/m, left positive
  double slip = 0;
  double spin_mps = 0;
};

std::vector<Segment> segments_of(Scenario scenario) {
  constexpr double kTurnCurvature = 1.0 / 8.0;
  switch (scenario) {
    case Scenario::kTrack20:
      return {{2.0, 1.5, 0.0}, {3.0, 1.5, 0.08}, {4.0, 1.5, -0.06},
              {3.0, 1.5, 0.0}, {1.0, 1.5, 0.0},  {2.5, 0.0, 0.0}};
    case Scenario::kLoop: {
      // Two half circles of radius 8 m joined by straights; each turn (ramp, arc, ramp) turns by exactly pi.
      constexpr double kSpeed = 2.0;
      const double arc_s =
          (8.0 * std::numbers::pi - kSpeed * 1.0) / kSpeed;  // the two 1 s ramps turn by kappa * 2 m
      return {{2.0, kSpeed, 0.0},
              {4.0, kSpeed, 0.0},
              {1.0, kSpeed, kTurnCurvature},
              {arc_s, kSpeed, kTurnCurvature},
              {1.0, kSpeed, 0.0},
              {5.0, kSpeed, 0.0},
              {1.0, kSpeed, kTurnCurvature},
              {arc_s, kSpeed, kTurnCurvature},
              {1.0, kSpeed, 0.0},
              {2.0, 0.0, 0.0}};
    }
    case Scenario::kStop:
      return {{2.0, 1.5, 0.0}, {4.0, 1.5, 0.05}, {2.0, 0.0, 0.05}, {5.0, 0.0, 0.05},
              {2.0, 1.5, 0.0}, {2.0, 1.5, 0.0},  {2.0, 0.0, 0.0}};
    case Scenario::kSlip:
      return {{2.0, 1.2, 0.0},           {3.0, 1.2, 0.04},     {4.0, 1.2, 0.0, 0.25},  {1.0, 0.0, 0.0, 0.25},
              {3.0, 0.0, 0.0, 0.0, 0.8}, {2.0, 1.2, 0.0, 0.1}, {3.0, 1.2, -0.04, 0.1}, {2.0, 0.0, 0.0}};
  }
  return {};
}

}  // namespace

Trajectory::Trajectory(Scenario scenario, const WheelConfig& wheels, const Terrain& terrain)
    : terrain_(terrain),
      reference_x_m_(wheels.steering == SteeringMode::kAckermannFront ? -wheels.wheelbase_m / 2 : 0.0),
      wheelbase_m_(wheels.wheelbase_m),
      track_m_(wheels.track_m) {
  // The start pose puts the vehicle origin at the world origin, heading along +x.
  Sample state{reference_x_m_, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  samples_.push_back(state);
  double speed = 0;
  double curvature = 0;
  const double dt = static_cast<double>(kStepNs) * 1e-9;
  for (const Segment& segment : segments_of(scenario)) {
    const auto steps = static_cast<int>(std::lround(segment.duration_s / dt));
    const double start_speed = speed;
    const double start_curvature = curvature;
    for (int step = 1; step <= steps; ++step) {
      const double f = static_cast<double>(step) / steps;
      speed = start_speed + (segment.end_speed_mps - start_speed) * f;
      curvature = start_curvature + (segment.end_curvature - start_curvature) * f;
      // The speed is along the ground: project it onto the plane by the slope along the heading.
      const Eigen::Vector2d heading(std::cos(state.yaw), std::sin(state.yaw));
      const double slope = terrain_.gradient(state.x, state.y).dot(heading);
      const double planar_speed = speed / std::sqrt(1 + slope * slope);
      // Curvature is per metre of ground, so a turn turns by the same angle on a slope.
      const double yaw_rate = speed * curvature;
      const double mid_yaw = state.yaw + 0.5 * yaw_rate * dt;
      state.x += planar_speed * dt * std::cos(mid_yaw);
      state.y += planar_speed * dt * std::sin(mid_yaw);
      state.yaw += yaw_rate * dt;
      state.speed = speed;
      state.planar_speed = planar_speed;
      state.yaw_rate = yaw_rate;
      state.curvature = curvature;
      state.path_length_m += speed * dt;
      state.slip = segment.slip;
      state.spin = segment.spin_mps;
      samples_.push_back(state);
    }
  }
}

Eigen::Isometry3d Trajectory::pose_on_ground(double x, double y, double yaw) const {
  const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d left(-heading.y(), heading.x());
  const Eigen::Vector2d origin = Eigen::Vector2d(x, y) - reference_x_m_ * heading;
  const auto ground = [&](double forward, double lateral) {
    const Eigen::Vector2d p = origin + forward * heading + lateral * left;
    return terrain_.height(p.x(), p.y());
  };
  const double half_base = wheelbase_m_ / 2;
  const double half_track = track_m_ / 2;
  const double front_left = ground(half_base, half_track);
  const double front_right = ground(half_base, -half_track);
  const double rear_left = ground(-half_base, half_track);
  const double rear_right = ground(-half_base, -half_track);
  const double pitch = std::atan2((rear_left + rear_right) - (front_left + front_right), 2 * wheelbase_m_);
  const double roll = std::atan2((front_left + rear_left) - (front_right + rear_right), 2 * track_m_);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  pose.translation() =
      Eigen::Vector3d(origin.x(), origin.y(), (front_left + front_right + rear_left + rear_right) / 4);
  return pose;
}

VehicleState Trajectory::at(std::int64_t t_ns) const {
  const std::int64_t clamped = std::clamp<std::int64_t>(t_ns, 0, duration_ns());
  const auto index = static_cast<std::size_t>(clamped / kStepNs);
  const std::size_t next = std::min(index + 1, samples_.size() - 1);
  const double f = static_cast<double>(clamped % kStepNs) / static_cast<double>(kStepNs);
  const Sample& a = samples_[index];
  const Sample& b = samples_[next];
  const auto mix = [f](double p, double q) { return p + (q - p) * f; };
  VehicleState state;
  state.t_ns = t_ns;
  state.world_from_vehicle = pose_on_ground(mix(a.x, b.x), mix(a.y, b.y), mix(a.yaw, b.yaw));
  state.speed_mps = b.speed;
  state.planar_speed_mps = b.planar_speed;
  state.yaw_rate_rps = b.yaw_rate;
  state.curvature = b.curvature;
  state.path_length_m = mix(a.path_length_m, b.path_length_m);
  state.slip = b.slip;
  state.spin_mps = b.spin;
  return state;
}

}  // namespace ravon::mocks::sim
