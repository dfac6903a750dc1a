#pragma once
// Independently moving objects ("disturbers") of the simulated world. Each has an object frame (x forward,
// y left, z up, origin on the ground below it, or at the pivot of a branch) and a world pose per frame.
#include <Eigen/Geometry>
#include <cstdint>

namespace ravon::mocks::sim {

enum class DisturberKind { kWalker, kVehicle, kBranch, kGrass };

const char* to_string(DisturberKind kind);

struct DisturberState {
  std::uint8_t id = 0;  // its value in the object-id image (1..N)
  DisturberKind kind = DisturberKind::kWalker;
  Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();
};

}  // namespace ravon::mocks::sim
