#pragma once
// True image motion for scoring wrong-flow filtering. A pixel seen in the left image of frame `previous`
// is back-projected with that frame's depth (nearest pixel), moved with the object it belongs to (static
// world, or disturber k by its pose change) and projected into the left image of `current`. The ego-motion
// position is the same point treated as static world. Sky (infinite depth) moves by camera rotation only.
// Later code flags wrong flow where |true_position - ego_position| > 2 px.
#include <Eigen/Core>
#include <cstdint>

#include "hal/calibration.hpp"
#include "hal/result.hpp"
#include "mocks/sim/world.hpp"

namespace ravon::mocks::sim {

struct PixelMotion {
  Eigen::Vector2d true_position = Eigen::Vector2d::Zero();  // in current's left image (pixels)
  Eigen::Vector2d ego_position = Eigen::Vector2d::Zero();   // as if it were static world
  bool true_in_front = false;  // the point is in front of the current camera (false: no valid projection)
  bool ego_in_front = false;
  std::uint8_t object_id = 0;
  float depth_m = 0;  // at previous
};

// `pinhole` is the left camera's undistorted intrinsics (SimWorld::calibration().left; distortion is
// ignored). Fails with kInvalidData when the pixel lies outside the previous image.
hal::Result<PixelMotion> pixel_motion(const GroundTruthFrame& previous, const GroundTruthFrame& current,
                                      const hal::CameraIntrinsics& pinhole, const Eigen::Vector2d& pixel);

}  // namespace ravon::mocks::sim
