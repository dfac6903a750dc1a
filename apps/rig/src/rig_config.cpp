#include "rig/rig_config.hpp"

#include <fstream>
#include <sstream>

#include "sections.hpp"

namespace ravon::rig {

const char* to_string(SourceKind kind) {
  switch (kind) {
    case SourceKind::kSim:
      return "sim";
    case SourceKind::kGige:
      return "gige";
    case SourceKind::kKitti:
      return "kitti";
    case SourceKind::kAsl:
      return "asl";
    case SourceKind::kRecording:
      return "recording";
  }
  return "unknown";
}

const char* to_string(CalibrationFormat format) {
  switch (format) {
    case CalibrationFormat::kKitti:
      return "kitti";
    case CalibrationFormat::kAsl:
      return "asl";
    case CalibrationFormat::kOpenCv:
      return "opencv";
  }
  return "unknown";
}

const char* to_string(CanBackend backend) {
  switch (backend) {
    case CanBackend::kSocketCan:
      return "socketcan";
    case CanBackend::kSlcan:
      return "slcan";
    case CanBackend::kMock:
      return "mock";
    case CanBackend::kNone:
      return "none";
  }
  return "unknown";
}

namespace {

// The simulated vehicle drives with the rig's wheels, so that its DSP and the odometry agree.
void apply_wheels_to_sim(YamlSection& top, const drivers::can::WheelGeometry& wheels,
                         mocks::sim::SimConfig& sim) {
  using drivers::can::SteeringMode;
  switch (wheels.mode) {
    case SteeringMode::kSkidSteer:
      sim.wheels.steering = mocks::sim::SteeringMode::kSkid;
      break;
    case SteeringMode::kAckermann:
      sim.wheels.steering = mocks::sim::SteeringMode::kAckermannFront;
      break;
    case SteeringMode::kFourWheelSteering:
      sim.wheels.steering = mocks::sim::SteeringMode::kFourWheel;
      break;
  }
  const double ticks = wheels.ticks_per_revolution;
  if (ticks != std::floor(ticks) || ticks < 1 || ticks > 1e9) {
    top.error("wheels", "ticks_per_revolution must be a whole number for the simulated DSP");
    return;
  }
  sim.wheels.ticks_per_revolution = static_cast<int>(ticks);
  sim.wheels.wheel_radius_m = wheels.wheel_radius_m;
  sim.wheels.wheelbase_m = wheels.wheelbase_m;
  sim.wheels.track_m = wheels.track_m;
  if (auto valid = mocks::sim::validate(sim); !valid) top.error("wheels", valid.error().message);
}

// Rules that span sections: what each source and backend needs, and what it must not be given.
void check_combination(YamlSection& top, RigConfig& rig) {
  const bool gige = rig.source.kind == SourceKind::kGige;
  if (gige && !rig.cameras) top.error("cameras", "required when source.kind is gige");
  if (!gige && rig.cameras)
    top.error("cameras",
              std::string("used only when source.kind is gige, not ") + to_string(rig.source.kind));
  if (gige && !rig.calibration) top.error("calibration", "required when source.kind is gige");
  if (gige && !rig.vehicle_from_camera && !rig.head)
    top.error("extrinsics",
              "required when source.kind is gige (a calibration's body frame is not the vehicle's), unless "
              "head gives the cameras' pan/tilt chain");
  if (rig.head && rig.vehicle_from_camera)
    top.error("head",
              "given together with extrinsics, which it replaces: the pan/tilt chain moves the "
              "cameras (its tilt_from_camera mounts them); remove extrinsics");
  if (rig.vehicle_from_camera && rig.source.kind == SourceKind::kSim &&
      rig.source.sim.head.profile != mocks::sim::HeadProfile::kFixed)
    top.error("extrinsics",
              "given, but source.head moves the simulated cameras on the world's pan/tilt chain; remove "
              "extrinsics");
  const bool has_can = rig.can.backend != CanBackend::kNone;
  if (has_can && !rig.wheels)
    top.error("wheels", std::string("required with can.backend ") + to_string(rig.can.backend));
  if (!has_can && rig.wheels) top.error("wheels", "given, but can.backend is none: nothing reads wheels");
  if (rig.can.backend == CanBackend::kMock && !rig.can.replay && rig.source.kind != SourceKind::kSim &&
      rig.source.kind != SourceKind::kRecording)
    top.error("can",
              std::string("backend mock needs can.replay (a recording folder with can0) with source.kind ") +
                  to_string(rig.source.kind) + ": it has no DSP frames of its own");
  if (rig.source.kind == SourceKind::kSim && rig.wheels)
    apply_wheels_to_sim(top, *rig.wheels, rig.source.sim);
}

}  // namespace

hal::Result<RigConfig> parse_rig(std::string_view text, std::string file_name,
                                 std::filesystem::path base_dir) {
  auto node = parse_yaml(std::string(text), file_name);
  if (!node) return tl::unexpected(node.error());
  auto errors = std::make_shared<YamlErrors>(file_name);
  YamlSection top(*node, "", errors);
  RigConfig rig;
  top.optional("name", rig.name);
  detail::read_source(top.section("source", true), base_dir, rig.source);
  if (top.has("cameras")) detail::read_cameras(top.section("cameras"), rig.cameras.emplace());
  if (top.has("calibration"))
    detail::read_calibration(top.section("calibration"), base_dir, rig.calibration.emplace());
  detail::read_can(top.section("can", true), base_dir, rig.can);
  if (top.has("wheels")) detail::read_wheels(top.section("wheels"), rig.wheels.emplace());
  if (top.has("extrinsics"))
    detail::read_extrinsics(top.section("extrinsics"), rig.vehicle_from_camera.emplace());
  if (top.has("head")) detail::read_head(top.section("head"), rig.head.emplace());
  detail::read_time(top.section("time"), rig.time);
  detail::read_vo(top.section("vo"), rig.vo);
  detail::read_filter(top.section("filter"), rig.filter);
  detail::read_dds(top.section("dds"), base_dir, rig.dds);
  detail::read_map(top.section("map"), rig.map);
  top.finish();
  if (errors->empty()) check_combination(top, rig);
  if (!errors->empty()) return hal::make_error(hal::ErrorCode::kConfig, errors->joined());
  return rig;
}

hal::Result<RigConfig> load_rig(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return hal::make_error(hal::ErrorCode::kIo, file.string() + ": cannot open for reading");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) return hal::make_error(hal::ErrorCode::kIo, file.string() + ": read failed");
  return parse_rig(text.str(), file.string(), std::filesystem::absolute(file).parent_path());
}

hal::Status require_fixed_cameras(const RigConfig& rig, std::string_view program) {
  const bool moving_sim =
      rig.source.kind == SourceKind::kSim && rig.source.sim.head.profile != mocks::sim::HeadProfile::kFixed;
  if (!rig.head && !moving_sim) return {};
  return hal::make_error(hal::ErrorCode::kConfig,
                         "rig '" + rig.name + "': " + (rig.head ? "head:" : "source.head.profile") +
                             " puts the cameras on a pan/tilt unit, which " + std::string(program) +
                             " does not follow yet; it would take the moving cameras for fixed ones. Mount "
                             "them fixed and give extrinsics: instead");
}

}  // namespace ravon::rig
