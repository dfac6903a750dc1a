#pragma once
// A rigid transform as the rig file mounts one frame in another:
//   {translation_m: [x, y, z], roll_deg, pitch_deg, yaw_deg}   (translation required, angles default 0)
// The angles turn a frame that, with all of them zero, looks straight ahead along the parent's x:
//  - a body frame (x forward, y left, z up: a pan/tilt unit's stages) then coincides with its parent;
//  - a camera (optical z along the parent's x, image x along -y, image y along -z) is turned by R_ahead.
// R = Rz(yaw) * Ry(pitch) * Rx(roll) * R_ahead (R_ahead the identity for a body frame), about the parent's
// axes. So pitch_deg > 0 looks down, yaw_deg > 0 looks left, roll_deg > 0 lowers the right side.
#include "hal/geometry.hpp"
#include "rig/yaml_section.hpp"

namespace ravon::rig::detail {

enum class MountedFrame { kBody, kCamera };

// Reads `section` (and finishes it) into parent_from_frame.
void read_mounting(YamlSection section, MountedFrame frame, hal::RigidTransform& parent_from_frame);

}  // namespace ravon::rig::detail
