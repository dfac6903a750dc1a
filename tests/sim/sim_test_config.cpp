#include "sim_test_config.hpp"

namespace ravon::mocks::sim::testing {

SimConfig small_config(std::uint64_t seed, Scenario scenario) {
  SimConfig config;
  config.seed = seed;
  config.scenario = scenario;
  config.rig.width = 160;
  config.rig.height = 120;
  config.rig.fx = 125;
  config.rig.fy = 125;
  config.rig.cx = 79.5;
  config.rig.cy = 59.5;
  config.scene.terrain_texture_size = 512;
  config.scene.atlas_size = 512;
  config.scene.terrain_cell_m = 1.0;
  config.scene.margin_m = 40;
  return config;
}

}  // namespace ravon::mocks::sim::testing
