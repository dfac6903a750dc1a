#pragma once
// The built-in simulated world as a rig: its DSP on a mock bus, its wheels and its links' latencies.
// ravon-vo --sim runs it; ravon-record --sim writes it into the recording as rig.yaml, so that
// ravon-vo --asl replays the recording with its odometry, as the live run had it.
#include <string>

#include "mocks/sim/config.hpp"
#include "rig/rig_config.hpp"

namespace ravon::rig {

RigConfig simulated_rig(const mocks::sim::SimConfig& sim);

// simulated_rig(sim) as a rig file. It holds what a rig file can say of the world (scenario, seed,
// coverage, image size and rate, wheels, latencies), so parse_rig reads it back into the same rig for
// every world that differs from the defaults in those alone.
std::string simulated_rig_yaml(const mocks::sim::SimConfig& sim);

}  // namespace ravon::rig
