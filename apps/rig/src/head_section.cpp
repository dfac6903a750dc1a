// The cameras on a pan/tilt unit: the chain of hal/pan_tilt_chain.hpp, its transforms mounted as
// mounting.hpp reads them, checked by timesync::validate.
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "mounting.hpp"
#include "read_helpers.hpp"
#include "sections.hpp"
#include "timesync/head_kinematics.hpp"

namespace ravon::rig::detail {
namespace {

constexpr double kRadPerDegree = std::numbers::pi / 180.0;
// An axis written with four digits ([0, 0.7071, 0.7071]) means a unit vector, and is normalised.
constexpr double kAxisLengthTolerance = 1e-3;

void read_axis(YamlSection& section, const std::string& key, std::array<double, 3>& axis) {
  std::vector<double> given;
  if (!section.optional(key, given)) return;
  if (given.size() != 3) {
    section.error(key, "expected a unit vector [x, y, z]");
    return;
  }
  const double length = std::hypot(given[0], given[1], given[2]);
  if (std::abs(length - 1) > kAxisLengthTolerance) {
    section.error(key, "expected a unit vector [x, y, z], got one of length " + shown(length));
    return;
  }
  for (std::size_t i = 0; i < 3; ++i) axis[i] = given[i] / length;
}

void read_limits_deg(YamlSection& section, const std::string& key, double& min_rad, double& max_rad) {
  std::vector<double> given;
  if (!section.optional(key, given)) return;
  if (given.size() != 2 || given[0] > given[1] || std::abs(given[0]) > 360 || std::abs(given[1]) > 360) {
    section.error(key, "expected [min, max] in degrees within [-360, 360], min <= max");
    return;
  }
  min_rad = given[0] * kRadPerDegree;
  max_rad = given[1] * kRadPerDegree;
}

}  // namespace

void read_head(YamlSection section, hal::PanTiltChain& chain) {
  read_mounting(section.section("vehicle_from_base", true), MountedFrame::kBody, chain.vehicle_from_base);
  read_axis(section, "pan_axis", chain.pan_axis);
  if (section.has("pan_from_tilt_joint"))
    read_mounting(section.section("pan_from_tilt_joint"), MountedFrame::kBody, chain.pan_from_tilt_joint);
  read_axis(section, "tilt_axis", chain.tilt_axis);
  read_mounting(section.section("tilt_from_camera", true), MountedFrame::kCamera, chain.tilt_from_camera);
  read_limits_deg(section, "pan_limits_deg", chain.pan_min_rad, chain.pan_max_rad);
  read_limits_deg(section, "tilt_limits_deg", chain.tilt_min_rad, chain.tilt_max_rad);
  if (auto valid = timesync::validate(chain); !valid) section.error(valid.error().message);
  section.finish();
}

}  // namespace ravon::rig::detail
