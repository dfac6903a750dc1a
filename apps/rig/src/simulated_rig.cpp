#include "rig/simulated_rig.hpp"

#include <yaml-cpp/yaml.h>

#include "mocks/can/sim_wheel_geometry.hpp"
#include "sections.hpp"

namespace ravon::rig {
namespace {

// The keys of source.head (sim_head_section.cpp).
void emit_head(YAML::Emitter& out, const mocks::sim::HeadConfig& head) {
  constexpr double kDeg = mocks::sim::kRadPerDeg;
  out << YAML::Key << "head" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "profile" << YAML::Value << detail::name_of(detail::kHeadProfiles, head.profile);
  out << YAML::Key << "pan_amplitude_deg" << YAML::Value << head.pan_amplitude_rad / kDeg;
  out << YAML::Key << "pan_frequency_hz" << YAML::Value << head.pan_frequency_hz;
  out << YAML::Key << "tilt_amplitude_deg" << YAML::Value << head.tilt_amplitude_rad / kDeg;
  out << YAML::Key << "tilt_frequency_hz" << YAML::Value << head.tilt_frequency_hz;
  out << YAML::Key << "step_period_s" << YAML::Value << head.step_period_s;
  out << YAML::Key << "max_rate_deg_s" << YAML::Value << head.max_rate_rad_s / kDeg;
  out << YAML::Key << "latency_ms" << YAML::Value << static_cast<double>(head.latency_ns) / 1e6;
  out << YAML::Key << "stamp_lag_ms" << YAML::Value << static_cast<double>(head.stamp_lag_ns) / 1e6;
  out << YAML::EndMap;
}

}  // namespace

RigConfig simulated_rig(const mocks::sim::SimConfig& sim) {
  RigConfig rig;
  rig.name = "sim";
  rig.source.kind = SourceKind::kSim;
  rig.source.sim = sim;
  rig.can.backend = CanBackend::kMock;
  rig.wheels = mocks::can::wheel_geometry_of(sim.wheels);
  rig.time.camera_clock.transport_latency_ns = sim.camera_clock.latency_ns;
  rig.time.dsp_clock.transport_latency_ns = sim.wheels.latency_ns;
  rig.time.ptu_clock.transport_latency_ns = sim.head.latency_ns;
  return rig;
}

std::string simulated_rig_yaml(const mocks::sim::SimConfig& sim) {
  const RigConfig rig = simulated_rig(sim);
  const drivers::can::WheelGeometry& wheels = *rig.wheels;
  YAML::Emitter out;
  out << YAML::Comment("the built-in simulated world (ravon-record --sim)") << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << rig.name;
  out << YAML::Key << "source" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "kind" << YAML::Value << to_string(SourceKind::kSim);
  out << YAML::Key << "scenario" << YAML::Value << mocks::sim::to_string(sim.scenario);
  out << YAML::Key << "seed" << YAML::Value << sim.seed;
  out << YAML::Key << "coverage" << YAML::Value << sim.disturbers.coverage;
  out << YAML::Key << "width" << YAML::Value << sim.rig.width;
  out << YAML::Key << "height" << YAML::Value << sim.rig.height;
  out << YAML::Key << "frame_rate_hz" << YAML::Value << sim.rig.frame_rate_hz;
  if (sim.head.profile != mocks::sim::HeadProfile::kFixed) emit_head(out, sim.head);
  out << YAML::EndMap;
  out << YAML::Key << "can" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "backend" << YAML::Value << to_string(rig.can.backend) << YAML::EndMap;
  out << YAML::Key << "wheels" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "mode" << YAML::Value << detail::name_of(detail::kSteeringModes, wheels.mode);
  out << YAML::Key << "wheel_radius_m" << YAML::Value << wheels.wheel_radius_m;
  out << YAML::Key << "ticks_per_revolution" << YAML::Value << wheels.ticks_per_revolution;
  out << YAML::Key << "wheelbase_m" << YAML::Value << wheels.wheelbase_m;
  out << YAML::Key << "track_m" << YAML::Value << wheels.track_m;
  if (wheels.mode == drivers::can::SteeringMode::kSkidSteer)
    out << YAML::Key << "effective_track_m" << YAML::Value << wheels.effective_track_m;
  out << YAML::EndMap;
  out << YAML::Key << "time" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "camera_latency_ms" << YAML::Value
      << static_cast<double>(rig.time.camera_clock.transport_latency_ns) / 1e6;
  out << YAML::Key << "dsp_latency_ms" << YAML::Value
      << static_cast<double>(rig.time.dsp_clock.transport_latency_ns) / 1e6;
  out << YAML::Key << "ptu_latency_ms" << YAML::Value
      << static_cast<double>(rig.time.ptu_clock.transport_latency_ns) / 1e6;
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace ravon::rig
