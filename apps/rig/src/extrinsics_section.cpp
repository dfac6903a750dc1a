// The fixed cameras' vehicle_from_camera (mounting.hpp has the angle convention).
#include "mounting.hpp"
#include "sections.hpp"

namespace ravon::rig::detail {

void read_extrinsics(YamlSection section, hal::RigidTransform& vehicle_from_camera) {
  read_mounting(section.section("vehicle_from_camera", true), MountedFrame::kCamera, vehicle_from_camera);
  section.finish();
}

}  // namespace ravon::rig::detail
