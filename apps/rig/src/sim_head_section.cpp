// The simulated world's pan/tilt unit (source.head, mocks::sim::HeadConfig): its scripted profile and the
// timing of its reports, in degrees and milliseconds. The world's validate() checks the values together.
#include <cmath>
#include <string>

#include "read_helpers.hpp"
#include "sections.hpp"

namespace ravon::rig::detail {
namespace {

void read_deg(YamlSection& section, const std::string& key, double& rad) {
  double deg = rad / mocks::sim::kRadPerDeg;
  if (section.optional(key, deg)) rad = deg * mocks::sim::kRadPerDeg;
}

}  // namespace

void read_sim_head(YamlSection section, mocks::sim::HeadConfig& head) {
  read_enum(section, "profile", head.profile, kHeadProfiles, false);
  read_deg(section, "pan_amplitude_deg", head.pan_amplitude_rad);
  section.optional("pan_frequency_hz", head.pan_frequency_hz);
  read_deg(section, "tilt_amplitude_deg", head.tilt_amplitude_rad);
  section.optional("tilt_frequency_hz", head.tilt_frequency_hz);
  read_positive(section, "step_period_s", head.step_period_s);
  read_deg(section, "max_rate_deg_s", head.max_rate_rad_s);
  read_ms_as_ns(section, "latency_ms", head.latency_ns);
  // Either sign: a unit that stamps late or early.
  double lag_ms = static_cast<double>(head.stamp_lag_ns) * 1e-6;
  if (section.optional("stamp_lag_ms", lag_ms)) {
    if (std::abs(lag_ms) <= 1000) {
      head.stamp_lag_ns = std::llround(lag_ms * 1e6);
    } else {
      section.error("stamp_lag_ms", "must lie in [-1000, 1000] ms, got " + shown(lag_ms));
    }
  }
  section.finish();
}

}  // namespace ravon::rig::detail
