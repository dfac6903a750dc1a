#include "mounting.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "read_helpers.hpp"

namespace ravon::rig::detail {
namespace {

using Matrix3 = std::array<double, 9>;  // row-major

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
  Matrix3 product{};
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column)
      for (int k = 0; k < 3; ++k)
        product[static_cast<std::size_t>(row * 3 + column)] +=
            a[static_cast<std::size_t>(row * 3 + k)] * b[static_cast<std::size_t>(k * 3 + column)];
  return product;
}

Matrix3 mounting_rotation(double roll_deg, double pitch_deg, double yaw_deg, MountedFrame frame) {
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  const double cr = std::cos(roll_deg * kRadPerDeg), sr = std::sin(roll_deg * kRadPerDeg);
  const double cp = std::cos(pitch_deg * kRadPerDeg), sp = std::sin(pitch_deg * kRadPerDeg);
  const double cy = std::cos(yaw_deg * kRadPerDeg), sy = std::sin(yaw_deg * kRadPerDeg);
  const Matrix3 rz{cy, -sy, 0, sy, cy, 0, 0, 0, 1};
  const Matrix3 ry{cp, 0, sp, 0, 1, 0, -sp, 0, cp};
  const Matrix3 rx{1, 0, 0, 0, cr, -sr, 0, sr, cr};
  const Matrix3 ahead = frame == MountedFrame::kCamera ? Matrix3{0, 0, 1, -1, 0, 0, 0, -1, 0}
                                                       : Matrix3{1, 0, 0, 0, 1, 0, 0, 0, 1};
  return multiply(rz, multiply(ry, multiply(rx, ahead)));
}

void read_angle(YamlSection& section, const std::string& key, double& degrees) {
  double read_value = 0;
  if (!section.optional(key, read_value)) return;
  if (std::abs(read_value) <= 360) {
    degrees = read_value;
  } else {
    section.error(key, "expected an angle in degrees within [-360, 360], got " + shown(read_value));
  }
}

}  // namespace

void read_mounting(YamlSection section, MountedFrame frame, hal::RigidTransform& parent_from_frame) {
  std::vector<double> translation;
  if (section.required("translation_m", translation)) {
    if (translation.size() == 3) {
      std::copy(translation.begin(), translation.end(), parent_from_frame.translation.begin());
    } else {
      section.error("translation_m", "expected [x, y, z] in metres");
    }
  }
  double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;
  read_angle(section, "roll_deg", roll_deg);
  read_angle(section, "pitch_deg", pitch_deg);
  read_angle(section, "yaw_deg", yaw_deg);
  parent_from_frame.rotation = mounting_rotation(roll_deg, pitch_deg, yaw_deg, frame);
  section.finish();
}

}  // namespace ravon::rig::detail
