#pragma once
// The static world: the terrain mesh and the scenery (rocks, trees, bushes, walls) placed from the seed at
// varied distances around the drive, keeping the path itself clear.
#include <cstdint>

#include "mesh.hpp"
#include "mocks/sim/config.hpp"
#include "mocks/sim/terrain.hpp"
#include "mocks/sim/trajectory.hpp"

namespace ravon::mocks::sim {

struct StaticScene {
  Mesh terrain;
  Mesh scenery;
};

StaticScene build_static_scene(std::uint64_t seed, const SceneConfig& config, const Terrain& terrain,
                               const Trajectory& trajectory);

}  // namespace ravon::mocks::sim
