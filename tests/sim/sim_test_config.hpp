#pragma once
#include "mocks/sim/config.hpp"

namespace ravon::mocks::sim::testing {

// A small, fast world: 160x120 images (the same field of view as 640x480 at f = 500) and small textures.
SimConfig small_config(std::uint64_t seed = 7, Scenario scenario = Scenario::kTrack20);

}  // namespace ravon::mocks::sim::testing
