#pragma once
// The pose of the camera on a pan/tilt unit for two joint angles, from the chain that hal/pan_tilt_chain.hpp
// describes, and the check of a chain before it is used.
#include <Eigen/Geometry>

#include "hal/pan_tilt_chain.hpp"
#include "hal/result.hpp"

namespace ravon::timesync {

// p_vehicle = vehicle_from_camera(chain, pan, tilt) * p_camera, for a chain that validate() accepts. The
// angles are used as given: the chain's limits are not enforced here.
Eigen::Isometry3d vehicle_from_camera(const hal::PanTiltChain& chain, double pan_rad, double tilt_rad);

// kConfig unless every axis is finite and of unit length within 1e-6 (an axis is not normalised here, so a
// wrong one is refused rather than silently turned into some direction), every rotation is orthonormal with
// determinant +1 within 1e-6, every translation is finite and each joint's limits are finite with
// min <= max.
hal::Status validate(const hal::PanTiltChain& chain);

}  // namespace ravon::timesync
