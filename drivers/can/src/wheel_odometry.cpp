#include "drivers/can/wheel_odometry.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "drivers/can/dsp_protocol.hpp"

namespace ravon::drivers::can {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint16_t kEncoderFaults[4] = {dsp::kEncoderFaultFL, dsp::kEncoderFaultFR, dsp::kEncoderFaultRL,
                                             dsp::kEncoderFaultRR};
constexpr std::size_t kLeftWheels[2] = {0, 2};
constexpr std::size_t kRightWheels[2] = {1, 3};

bool healthy(std::uint16_t status, std::size_t wheel) {
  return (status & kEncoderFaults[wheel]) == 0;
}

double side_mean(const std::array<double, 4>& rolled_m, const std::size_t (&wheels)[2],
                 std::uint16_t status) {
  double sum = 0;
  int count = 0;
  for (const auto wheel : wheels) {
    if (healthy(status, wheel)) {
      sum += rolled_m[wheel];
      ++count;
    }
  }
  // With both wheels of a side faulty, their readings are still the best there is.
  if (count == 0) return 0.5 * (rolled_m[wheels[0]] + rolled_m[wheels[1]]);
  return sum / count;
}

BodyMotion skid_steer_motion(const WheelGeometry& geometry, const std::array<double, 4>& rolled_m,
                             std::uint16_t status) {
  const double left = side_mean(rolled_m, kLeftWheels, status);
  const double right = side_mean(rolled_m, kRightWheels, status);
  return {
      .forward_m = 0.5 * (left + right), .left_m = 0, .yaw_rad = (right - left) / geometry.effective_track_m};
}

BodyMotion steered_motion(const WheelGeometry& geometry, const std::array<double, 4>& rolled_m,
                          const std::array<double, 4>& steering_rad, std::uint16_t status) {
  const double half_base = 0.5 * geometry.wheelbase_m;
  const double half_track = 0.5 * geometry.track_m;
  const std::array<Eigen::Vector2d, 4> positions{
      Eigen::Vector2d(half_base, half_track), Eigen::Vector2d(half_base, -half_track),
      Eigen::Vector2d(-half_base, half_track), Eigen::Vector2d(-half_base, -half_track)};
  // Each wheel's contact point moves by (a - c*y, b + c*x) for a body motion (a, b, c): along the
  // wheel it must match the rolled distance, across it it must be zero (no side slip).
  Eigen::Matrix<double, 8, 3> constraints = Eigen::Matrix<double, 8, 3>::Zero();
  Eigen::Matrix<double, 8, 1> measured = Eigen::Matrix<double, 8, 1>::Zero();
  for (std::size_t wheel = 0; wheel < 4; ++wheel) {
    const bool rear = wheel >= 2;
    const double angle = (rear && geometry.mode == SteeringMode::kAckermann) ? 0.0 : steering_rad[wheel];
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    const double x = positions[wheel].x();
    const double y = positions[wheel].y();
    const auto row = static_cast<Eigen::Index>(2 * wheel);
    const double weight = healthy(status, wheel) ? 1.0 : 0.0;
    constraints.row(row) << weight * c, weight * s, weight * (-c * y + s * x);
    measured(row) = weight * rolled_m[wheel];
    constraints.row(row + 1) << -s, c, s * y + c * x;
  }
  const Eigen::Vector3d motion = constraints.colPivHouseholderQr().solve(measured);
  return {.forward_m = motion.x(), .left_m = motion.y(), .yaw_rad = motion.z()};
}

// The displacement, in the frame at the start, of moving along a constant-curvature arc.
Eigen::Vector2d arc_displacement(const BodyMotion& motion) {
  const double angle = motion.yaw_rad;
  if (std::abs(angle) < 1e-9) return {motion.forward_m, motion.left_m};
  const double sin_term = std::sin(angle) / angle;
  const double cos_term = (1.0 - std::cos(angle)) / angle;
  return {motion.forward_m * sin_term - motion.left_m * cos_term,
          motion.forward_m * cos_term + motion.left_m * sin_term};
}

double wrap_angle(double angle) {
  return std::remainder(angle, 2.0 * kPi);
}

}  // namespace

BodyMotion body_motion(const WheelGeometry& geometry, const std::array<double, 4>& rolled_m,
                       const std::array<double, 4>& steering_rad, std::uint16_t status) {
  if (geometry.mode == SteeringMode::kSkidSteer) return skid_steer_motion(geometry, rolled_m, status);
  return steered_motion(geometry, rolled_m, steering_rad, status);
}

hal::Pose2 compose(const hal::Pose2& pose, const BodyMotion& motion) {
  const Eigen::Vector2d local = arc_displacement(motion);
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  return {.x = pose.x + c * local.x() - s * local.y(),
          .y = pose.y + s * local.x() + c * local.y(),
          .yaw = wrap_angle(pose.yaw + motion.yaw_rad)};
}

hal::Result<WheelOdometry> WheelOdometry::create(const WheelGeometry& geometry, const OdometryNoise& noise) {
  return validate(geometry).map([&] { return WheelOdometry(geometry, noise); });
}

WheelOdometry::WheelOdometry(const WheelGeometry& geometry, const OdometryNoise& noise)
    : geometry_(geometry), noise_(noise) {}

hal::OdometrySample WheelOdometry::update(const hal::WheelSample& sample) {
  if (previous_) {
    const double metres_per_tick = 2.0 * kPi * geometry_.wheel_radius_m / geometry_.ticks_per_revolution;
    std::array<double, 4> rolled_m{};
    std::array<double, 4> steering_rad{};
    for (std::size_t wheel = 0; wheel < 4; ++wheel) {
      rolled_m[wheel] = static_cast<double>(sample.ticks[wheel] - previous_->ticks[wheel]) * metres_per_tick;
      steering_rad[wheel] = 0.5 * (sample.steering_rad[wheel] + previous_->steering_rad[wheel]);
    }
    const BodyMotion motion = body_motion(geometry_, rolled_m, steering_rad, sample.status);
    const double distance = std::hypot(motion.forward_m, motion.left_m);
    const hal::Pose2 before = current_.pose;
    current_.pose = compose(before, motion);
    current_.distance_m += distance;
    propagate_covariance(before, motion, distance);
  }
  current_.stamps = sample.stamps;
  current_.sequence = sample.sequence;
  current_.status = sample.status;
  previous_ = sample;
  return current_;
}

void WheelOdometry::propagate_covariance(const hal::Pose2& before, const BodyMotion& motion,
                                         double distance_m) {
  const Eigen::Vector2d local = arc_displacement(motion);
  const double c = std::cos(before.yaw);
  const double s = std::sin(before.yaw);
  Eigen::Matrix3d pose_jacobian = Eigen::Matrix3d::Identity();
  pose_jacobian(0, 2) = -s * local.x() - c * local.y();
  pose_jacobian(1, 2) = c * local.x() - s * local.y();
  Eigen::Matrix3d motion_jacobian = Eigen::Matrix3d::Identity();
  motion_jacobian.topLeftCorner<2, 2>() << c, -s, s, c;
  const Eigen::Vector3d step_variance(
      noise_.forward_variance_per_m * distance_m, noise_.lateral_variance_per_m * distance_m,
      noise_.yaw_variance_per_m * distance_m + noise_.yaw_variance_per_rad * std::abs(motion.yaw_rad));
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> covariance(current_.covariance.data());
  covariance = pose_jacobian * covariance * pose_jacobian.transpose() +
               motion_jacobian * step_variance.asDiagonal() * motion_jacobian.transpose();
}

}  // namespace ravon::drivers::can
