#pragma once
// Rotations as ROS 2 carries them (geometry_msgs/Quaternion: x, y, z, w) and as hal holds them.
#include <array>

namespace ravon::drivers::dds {

struct Quaternion {
  double x = 0;
  double y = 0;
  double z = 0;
  double w = 1;
};

// How far from 1 the norm of a received orientation may be.
inline constexpr double kUnitQuaternionTolerance = 1e-6;
// A unit quaternion about z has |x|, |y| at rounding level; more than this is a tilted pose.
inline constexpr double kPlanarTolerance = 1e-6;

Quaternion quaternion_from_yaw(double yaw);
double yaw_from_quaternion(const Quaternion& q);
// `rotation` is row-major 3x3 and orthonormal.
Quaternion quaternion_from_rotation(const std::array<double, 9>& rotation);
// `q` need not be normalised; it is normalised first.
std::array<double, 9> rotation_from_quaternion(const Quaternion& q);

}  // namespace ravon::drivers::dds
