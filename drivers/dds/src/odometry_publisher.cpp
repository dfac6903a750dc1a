#include "drivers/dds/odometry_publisher.hpp"

#include <algorithm>
#include <cmath>

namespace ravon::drivers::dds {

namespace {

using Matrix3 = std::array<double, 9>;  // row-major

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
  Matrix3 product{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      for (std::size_t k = 0; k < 3; ++k) product[i * 3 + j] += a[i * 3 + k] * b[k * 3 + j];
    }
  }
  return product;
}

Matrix3 transpose(const Matrix3& a) {
  return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]};
}

// The covariance of the motion from `before` to `after`, in the frame of `before`. The kinematics grow the
// pose covariance as after = F before F^T + G step G^T (drivers/can's WheelOdometry), F the Jacobian of the
// composition with respect to the pose before and G the rotation into the odometry frame; this solves for
// the step. A stream whose covariance shrank (a restart) floors the variances.
Matrix3 step_covariance(const hal::OdometrySample& before, const hal::OdometrySample& after) {
  const double c = std::cos(before.pose.yaw);
  const double s = std::sin(before.pose.yaw);
  const Matrix3 f{1, 0, -(after.pose.y - before.pose.y), 0, 1, after.pose.x - before.pose.x, 0, 0, 1};
  const Matrix3 g{c, -s, 0, s, c, 0, 0, 0, 1};
  const Matrix3 propagated = multiply(multiply(f, before.covariance), transpose(f));
  Matrix3 added{};
  for (std::size_t i = 0; i < added.size(); ++i) added[i] = after.covariance[i] - propagated[i];
  return multiply(multiply(transpose(g), added), g);
}

// Symmetric, variances at least kMinTwistVariance, correlations within +-1.
Matrix3 sane(const Matrix3& m) {
  Matrix3 out{};
  for (std::size_t i = 0; i < 3; ++i) out[i * 4] = std::max(m[i * 4], kMinTwistVariance);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i + 1; j < 3; ++j) {
      const double limit = std::sqrt(out[i * 4] * out[j * 4]);
      out[i * 3 + j] = out[j * 3 + i] = std::clamp(0.5 * (m[i * 3 + j] + m[j * 3 + i]), -limit, limit);
    }
  }
  return out;
}

}  // namespace

PlanarTwist finite_difference_twist(const hal::OdometrySample& before, const hal::OdometrySample& after) {
  const double dt_s =
      static_cast<double>(publication_stamp(after.stamps).ns - publication_stamp(before.stamps).ns) * 1e-9;
  if (!(dt_s > 0)) return {};
  const double dx = after.pose.x - before.pose.x;
  const double dy = after.pose.y - before.pose.y;
  const double c = std::cos(before.pose.yaw);
  const double s = std::sin(before.pose.yaw);
  const double dyaw = std::remainder(after.pose.yaw - before.pose.yaw, 2 * M_PI);
  Matrix3 rate_covariance = step_covariance(before, after);
  for (double& v : rate_covariance) v /= dt_s * dt_s;
  return {(c * dx + s * dy) / dt_s, (-s * dx + c * dy) / dt_s, dyaw / dt_s, sane(rate_covariance)};
}

hal::Result<OdometryPublisher> OdometryPublisher::create(const Participant& participant,
                                                         const OdometryPublisherConfig& config) {
  auto name = dds_topic_name(config.topic);
  if (!name) return tl::unexpected(name.error());
  auto topic = Topic<OdometryMsg>::create(participant, *name);
  if (!topic) return tl::unexpected(topic.error());
  auto writer = Writer<OdometryMsg>::create(participant, *topic, QosProfile::kStream);
  if (!writer) return tl::unexpected(writer.error());
  return OdometryPublisher(std::move(*topic), std::move(*writer), config.frames);
}

hal::Status OdometryPublisher::publish(const hal::OdometrySample& sample) {
  const PlanarTwist twist = previous_ ? finite_difference_twist(*previous_, sample) : PlanarTwist{};
  to_ros_odometry(sample, twist, frames_, message_);
  previous_ = sample;
  return writer_.write(message_);
}

}  // namespace ravon::drivers::dds
