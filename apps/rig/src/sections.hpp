#pragma once
// The readers of the rig file's sections (one file each); parse_rig calls them in order and then checks
// what spans sections.
#include <filesystem>

#include "read_helpers.hpp"
#include "rig/rig_config.hpp"
#include "rig/yaml_section.hpp"

namespace ravon::rig::detail {

inline constexpr EnumNames<mocks::sim::HeadProfile, 4> kHeadProfiles{
    {{"fixed", mocks::sim::HeadProfile::kFixed},
     {"sinusoid", mocks::sim::HeadProfile::kSinusoid},
     {"steps", mocks::sim::HeadProfile::kSteps},
     {"held", mocks::sim::HeadProfile::kHeld}}};

inline constexpr EnumNames<drivers::can::SteeringMode, 3> kSteeringModes{
    {{"skid", drivers::can::SteeringMode::kSkidSteer},
     {"ackermann", drivers::can::SteeringMode::kAckermann},
     {"four_wheel", drivers::can::SteeringMode::kFourWheelSteering}}};

void read_source(YamlSection section, const std::filesystem::path& base_dir, SourceConfig& source);
void read_sim_head(YamlSection section, mocks::sim::HeadConfig& head);
void read_cameras(YamlSection section, aravis::StereoRigConfig& cameras);
void read_calibration(YamlSection section, const std::filesystem::path& base_dir,
                      CalibrationFile& calibration);
void read_can(YamlSection section, const std::filesystem::path& base_dir, CanConfig& can);
void read_wheels(YamlSection section, drivers::can::WheelGeometry& wheels);
void read_extrinsics(YamlSection section, hal::RigidTransform& vehicle_from_camera);
void read_head(YamlSection section, hal::PanTiltChain& chain);
void read_time(YamlSection section, TimeConfig& time);
void read_vo(YamlSection section, vo::OdometryParams& params);
void read_filter(YamlSection section, FilterConfig& filter);
void read_dds(YamlSection section, const std::filesystem::path& base_dir, DdsConfig& dds);
void read_map(YamlSection section, MapConfig& map);

}  // namespace ravon::rig::detail
