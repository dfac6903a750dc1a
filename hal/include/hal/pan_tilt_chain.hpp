#pragma once
// The kinematic chain of a camera head on a pan/tilt unit, as plain values (timesync/head_kinematics.hpp
// computes with it and checks it):
//   vehicle_from_camera(pan, tilt) = vehicle_from_base * Rot(pan_axis, pan) * pan_from_tilt_joint
//                                    * Rot(tilt_axis, tilt) * tilt_from_camera
// pan_axis is a unit vector in the base frame, tilt_axis one in the tilt joint's frame; a positive angle
// turns counter-clockwise about its axis (right-hand rule). "camera" is the raw (unrectified) left camera:
// the frame of the calibration's body_from_left and of the rig's fixed extrinsics.vehicle_from_camera.
#include <array>
#include <numbers>

#include "hal/geometry.hpp"

namespace ravon::hal {

struct PanTiltChain {
  RigidTransform vehicle_from_base;  // the unit's fixed base on the vehicle
  std::array<double, 3> pan_axis{0, 0, 1};
  RigidTransform pan_from_tilt_joint;  // the pan stage to the tilt joint, at pan 0
  std::array<double, 3> tilt_axis{0, 1, 0};
  RigidTransform tilt_from_camera;  // the tilt stage to the left camera, at tilt 0
  // The unit's range (that of the simulated one): pan +-45 degrees, tilt +-15 degrees.
  double pan_min_rad = -std::numbers::pi / 4;
  double pan_max_rad = std::numbers::pi / 4;
  double tilt_min_rad = -std::numbers::pi / 12;
  double tilt_max_rad = std::numbers::pi / 12;
};

}  // namespace ravon::hal
