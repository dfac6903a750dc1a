#pragma once
// One rig, as one YAML file describes it (apps/rig/README.md has the schema; apps/rig/examples/ holds
// sim.yaml, bench.yaml and vehicle.yaml). Every part is the parameter struct of the layer that uses it;
// this file only adds what says which backend is chosen and where its files are.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "drivers/aravis/rig_config.hpp"
#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/slcan_bus.hpp"
#include "drivers/can/socketcan_bus.hpp"
#include "drivers/can/wheel_geometry.hpp"
#include "hal/geometry.hpp"
#include "hal/pan_tilt_chain.hpp"
#include "hal/result.hpp"
#include "local_map/params.hpp"
#include "mocks/sim/config.hpp"
#include "timesync/chrony_monitor.hpp"
#include "timesync/clock_mapper.hpp"
#include "timesync/frame_pairer.hpp"
#include "vo/odometry_delta.hpp"
#include "vo/odometry_gate.hpp"
#include "vo/params.hpp"

namespace ravon::rig {

// Where the stereo pairs come from: the simulated world, GigE/USB3 Vision cameras (real, or fake ones on
// the bench), a KITTI odometry sequence folder, an ASL/EuRoC folder, or a ravon recording (ASL layout).
enum class SourceKind { kSim, kGige, kKitti, kAsl, kRecording };

struct SourceConfig {
  SourceKind kind = SourceKind::kSim;
  mocks::sim::SimConfig sim;     // kSim
  std::filesystem::path folder;  // kKitti, kAsl, kRecording; absolute (resolved against the rig file)
};

enum class CalibrationFormat { kKitti, kAsl, kOpenCv };

struct CalibrationFile {
  CalibrationFormat format = CalibrationFormat::kOpenCv;
  // KITTI calib.txt, the ASL folder holding cam0/sensor.yaml and cam1/sensor.yaml, or an OpenCV stereo
  // YAML; absolute (resolved against the rig file).
  std::filesystem::path path;
  int width = 0;  // KITTI only: calib.txt does not carry the image size
  int height = 0;
};

enum class CanBackend { kSocketCan, kSlcan, kMock, kNone };

struct CanConfig {
  CanBackend backend = CanBackend::kNone;
  drivers::can::SocketCanConfig socketcan;  // kSocketCan: interface
  drivers::can::SlcanConfig slcan;          // kSlcan: device, bitrate
  // kMock: a recording folder whose can0 stream is played. Absent: the source's own DSP frames (the
  // simulated DSP, or the recording's can0).
  std::optional<std::filesystem::path> replay;
  std::uint32_t mock_bitrate = 500'000;  // kMock: the bus speed that spaces the frames' arrival stamps
  drivers::can::DspDecoderConfig decoder;
};

struct TimeConfig {
  timesync::ClockMapperConfig camera_clock;  // transport_latency_ns from camera_latency_ms
  timesync::ClockMapperConfig dsp_clock;     // transport_latency_ns from dsp_latency_ms
  timesync::ClockMapperConfig ptu_clock;     // the pan/tilt unit's; transport_latency_ns from ptu_latency_ms
  timesync::FramePairerConfig pairing;       // max_wait_ns from pairing_wait_ms
  // Absent: no chrony check (one computer, or the simulation).
  std::optional<timesync::ChronyMonitorConfig> ntp;
};

struct FilterConfig {
  vo::GateParams gate;
  vo::OdometryUncertainty odometry_uncertainty;
};

// The local obstacle map (vo/local_map): off unless `enabled` or ravon-vo --map.
struct MapConfig {
  bool enabled = false;
  local_map::LocalMapParams params;
};

// What ravon-vo publishes over DDS (drivers/dds/README.md): ROS 2 topic names and REP 105 frame ids.
// DDS Security: this program's enclave of an SROS2 keystore (ravon-keystore makes one). Both empty: the
// participant runs unsecured.
struct DdsSecurityConfig {
  std::filesystem::path keystore;
  std::string enclave;  // a ROS 2 enclave name, e.g. /ravon/vo
};

struct DdsConfig {
  bool publish = true;  // ravon-vo --no-publish turns it off too
  std::string vo_topic = "/vo/odom";
  std::string status_topic = "/vo/status";
  std::string tf_topic = "/tf";
  std::string map_topic = "/local_map";            // the local obstacle map (ravon-vo --map)
  std::string time_health_topic = "/time_health";  // the device clocks' mappings
  std::string odom_frame = "odom";                 // the VO's world: the vehicle where the run started
  std::string base_frame = "base_link";
  DdsSecurityConfig security;
};

struct RigConfig {
  std::string name;
  SourceConfig source;
  std::optional<aravis::StereoRigConfig> cameras;  // present exactly when source.kind is kGige
  // Absent: the source's own calibration (the simulated world's, the dataset's, the recording's).
  std::optional<CalibrationFile> calibration;
  CanConfig can;
  std::optional<drivers::can::WheelGeometry> wheels;  // present unless can.backend is kNone
  // Maps points of the left camera (x right, y down, z forward) into the vehicle frame (x forward, y left,
  // z up). Absent: the calibration's body_from_left, or the head's chain.
  std::optional<hal::RigidTransform> vehicle_from_camera;
  // The cameras on a pan/tilt unit: vehicle_from_camera follows the joint angles (timesync::HeadPoseHistory,
  // timesync::vehicle_from_camera), so the fixed one above is absent. Absent: fixed cameras, or, with
  // source sim and a moving source.sim.head, the simulated world's own chain (as its calibration is).
  std::optional<hal::PanTiltChain> head;
  TimeConfig time;
  vo::OdometryParams vo;
  FilterConfig filter;
  DdsConfig dds;
  MapConfig map;
};

const char* to_string(SourceKind kind);
const char* to_string(CalibrationFormat format);
const char* to_string(CanBackend backend);

// Reads and checks a rig file. Every problem is collected; the error (kConfig) holds one line per problem,
// "file:line:col: key.path: what". A file that cannot be read is kIo.
hal::Result<RigConfig> load_rig(const std::filesystem::path& file);

// The same for text in memory: `file_name` names it in messages, relative paths resolve against base_dir.
hal::Result<RigConfig> parse_rig(std::string_view text, std::string file_name,
                                 std::filesystem::path base_dir);

// kConfig for a rig whose cameras sit on a pan/tilt head (`head:`, or a simulated world whose head moves),
// which `program` cannot follow yet: it would take the moving cameras for fixed ones. ravon-vo follows it.
hal::Status require_fixed_cameras(const RigConfig& rig, std::string_view program);

}  // namespace ravon::rig
