#pragma once
// Both CAN sources of a rig whose cameras sit on a pan/tilt unit: the DSP's odometry (rig_source.hpp) and
// the unit's joint angles (HeadSource), from the rig's CAN backend:
//  - socketcan: a second socket on the same interface (each decoder leaves the other's frames alone);
//  - slcan: one adapter (a tty only one reader can own) split by drivers::can::SharedCanBus into an
//    endpoint for the DSP's identifiers and one for the unit's;
//  - mock: the replayed recording's can0 frames, or, with source sim, the simulated world's unit
//    (sim_ptu_source), whatever the backend; none (not sim): refused.
// Without a unit (fixed cameras: `world_head` null and no rig.head) the head source is null and the
// odometry is make_rig_source's.
#include <cstddef>
#include <memory>

#include "hal/result.hpp"
#include "mocks/sim/head.hpp"
#include "mocks/sim/wheels.hpp"
#include "odometry_input/head_feed.hpp"
#include "odometry_input/head_source.hpp"
#include "odometry_input/rig_source.hpp"
#include "rig/rig_config.hpp"

namespace ravon::odometry_input {

struct RigHeadSource {
  std::unique_ptr<HeadSource> source;  // null: fixed cameras
  // A finite source (a played recording or simulation): how many samples it holds at most. 0: a live bus.
  std::size_t finite_samples = 0;
};

struct RigSources {
  RigSource odometry;
  RigHeadSource head;
};

// `world_head`: the simulated world's unit, when the rig's source is the simulation and its head moves (it
// must outlive nothing: its samples are copied onto the bus).
hal::Result<RigSources> make_rig_sources(const rig::RigConfig& rig,
                                         const mocks::sim::WheelSimulator* world_wheels,
                                         const mocks::sim::HeadSimulator* world_head);

inline HeadFeedConfig head_feed_config_of(const RigHeadSource& source) {
  return head_feed_config_of(source.finite_samples);
}

}  // namespace ravon::odometry_input
