#include "timesync/se2.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ravon::timesync {
namespace {

using Matrix3 = std::array<double, 9>;

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
  Matrix3 out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) out[r * 3 + c] += a[r * 3 + k] * b[k * 3 + c];
  return out;
}

Matrix3 transpose(const Matrix3& a) {
  Matrix3 out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[r * 3 + c] = a[c * 3 + r];
  return out;
}

// a * m * a^T
Matrix3 sandwich(const Matrix3& a, const Matrix3& m) {
  return multiply(multiply(a, m), transpose(a));
}

}  // namespace

double wrap_angle(double radians) {
  const double wrapped = std::remainder(radians, 2.0 * std::numbers::pi);
  return wrapped <= -std::numbers::pi ? wrapped + 2.0 * std::numbers::pi : wrapped;
}

hal::Pose2 compose(const hal::Pose2& a, const hal::Pose2& b) {
  const double c = std::cos(a.yaw);
  const double s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrap_angle(a.yaw + b.yaw)};
}

hal::Pose2 inverse(const hal::Pose2& a) {
  const double c = std::cos(a.yaw);
  const double s = std::sin(a.yaw);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, wrap_angle(-a.yaw)};
}

hal::Pose2 between(const hal::Pose2& from, const hal::Pose2& to) {
  return compose(inverse(from), to);
}

hal::Pose2 interpolate(const hal::Pose2& a, const hal::Pose2& b, double fraction) {
  // log of the relative motion: a twist (vx, vy, w), scaled by the fraction, then exp.
  const hal::Pose2 d = between(a, b);
  const double w = d.yaw;
  double vx = d.x;
  double vy = d.y;
  if (std::abs(w) > 1e-9) {
    const double half = 0.5 * w;
    const double k = half / std::tan(half);  // V^-1 = [[k, half], [-half, k]]
    vx = k * d.x + half * d.y;
    vy = -half * d.x + k * d.y;
  }
  const double fw = fraction * w;
  hal::Pose2 step{fraction * vx, fraction * vy, fw};
  if (std::abs(fw) > 1e-9) {
    const double s = std::sin(fw) / fw;
    const double c = (1.0 - std::cos(fw)) / fw;
    step.x = s * fraction * vx - c * fraction * vy;
    step.y = c * fraction * vx + s * fraction * vy;
  }
  return compose(a, step);
}

Covariance3 between_covariance(const hal::Pose2& from, const Covariance3& from_cov, const hal::Pose2& to,
                               const Covariance3& to_cov) {
  // to = from * inc: d(to)/d(from) = J, d(to)/d(inc) = R(from.yaw).
  const Matrix3 j{1, 0, -(to.y - from.y), 0, 1, to.x - from.x, 0, 0, 1};
  const double c = std::cos(from.yaw);
  const double s = std::sin(from.yaw);
  const Matrix3 r_transpose{c, s, 0, -s, c, 0, 0, 0, 1};
  const Matrix3 propagated = sandwich(j, from_cov);
  Matrix3 added{};
  for (std::size_t i = 0; i < 9; ++i) added[i] = to_cov[i] - propagated[i];
  Matrix3 increment = sandwich(r_transpose, added);
  for (int r = 0; r < 3; ++r) {
    for (int col = r + 1; col < 3; ++col) {
      const double mean = 0.5 * (increment[r * 3 + col] + increment[col * 3 + r]);
      increment[r * 3 + col] = increment[col * 3 + r] = mean;
    }
  }
  for (int d = 0; d < 3; ++d) {
    if (increment[d * 4] < 0) {
      increment[d * 4] = 0;
      for (int k = 0; k < 3; ++k) {
        if (k != d) increment[d * 3 + k] = increment[k * 3 + d] = 0;
      }
    }
  }
  return increment;
}

}  // namespace ravon::timesync
