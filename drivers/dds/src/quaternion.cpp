#include "drivers/dds/quaternion.hpp"

#include <cmath>

namespace ravon::drivers::dds {

Quaternion quaternion_from_yaw(double yaw) {
  return Quaternion{0, 0, std::sin(yaw / 2), std::cos(yaw / 2)};
}

double yaw_from_quaternion(const Quaternion& q) {
  return std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
}

Quaternion quaternion_from_rotation(const std::array<double, 9>& r) {
  // Shepperd: take the largest of the four squared components for the division, for accuracy.
  const double trace = r[0] + r[4] + r[8];
  Quaternion q;
  if (trace > r[0] && trace > r[4] && trace > r[8]) {
    const double s = 2 * std::sqrt(1 + trace);
    q = {(r[7] - r[5]) / s, (r[2] - r[6]) / s, (r[3] - r[1]) / s, s / 4};
  } else if (r[0] > r[4] && r[0] > r[8]) {
    const double s = 2 * std::sqrt(1 + r[0] - r[4] - r[8]);
    q = {s / 4, (r[1] + r[3]) / s, (r[2] + r[6]) / s, (r[7] - r[5]) / s};
  } else if (r[4] > r[8]) {
    const double s = 2 * std::sqrt(1 + r[4] - r[0] - r[8]);
    q = {(r[1] + r[3]) / s, s / 4, (r[5] + r[7]) / s, (r[2] - r[6]) / s};
  } else {
    const double s = 2 * std::sqrt(1 + r[8] - r[0] - r[4]);
    q = {(r[2] + r[6]) / s, (r[5] + r[7]) / s, s / 4, (r[3] - r[1]) / s};
  }
  if (q.w < 0) q = {-q.x, -q.y, -q.z, -q.w};  // one of the two equal quaternions, w >= 0
  return q;
}

std::array<double, 9> rotation_from_quaternion(const Quaternion& in) {
  const double n = std::sqrt(in.x * in.x + in.y * in.y + in.z * in.z + in.w * in.w);
  const double x = in.x / n, y = in.y / n, z = in.z / n, w = in.w / n;
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

}  // namespace ravon::drivers::dds
