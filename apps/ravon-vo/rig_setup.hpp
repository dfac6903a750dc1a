#pragma once
// From a rig configuration to what the pipeline runs: the frame source, the odometry feed and prior
// builder (when the rig has odometry), the head feed and per-frame extrinsics (cameras on a pan/tilt unit:
// the rig's head:, or a simulated world whose head moves), and the pipeline's time, VO and filter settings.
// --sim, --kitti and
// --asl without a rig file are rigs too (rig::simulated_rig, dataset_rig).
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "drivers/dds/keystore/secure_participant.hpp"
#include "drivers/dds/occupancy_grid_publisher.hpp"
#include "drivers/dds/participant.hpp"
#include "drivers/dds/vo_publisher.hpp"
#include "frame_source.hpp"
#include "hal/result.hpp"
#include "odometry_input/head_extrinsics.hpp"
#include "odometry_input/head_feed.hpp"
#include "odometry_input/odometry_feed.hpp"
#include "odometry_input/prior_builder.hpp"
#include "pipeline_run.hpp"
#include "rig/rig_config.hpp"

namespace ravon::apps {

struct Setup {
  // The rig's dds.security, or ROS 2's ROS_SECURITY_* variables where the rig has none.
  drivers::dds::keystore::SecuritySettings security;
  // DDS odometry or publishing only; outlives the feed and the publisher.
  std::optional<drivers::dds::Participant> participant;
  std::unique_ptr<FrameSource> frames;
  std::unique_ptr<odometry_input::OdometryFeed> feed;  // null: no odometry
  std::optional<odometry_input::PriorBuilder> priors;
  // Cameras on a pan/tilt unit (null: fixed). options.head and options.head_feed point at them, which
  // stay where they are when the setup moves.
  std::unique_ptr<odometry_input::HeadFeed> head_feed;
  std::unique_ptr<odometry_input::HeadExtrinsics> head;
  // Of the rectified left camera; on a pan/tilt unit, at zero joint angles.
  Eigen::Isometry3d vehicle_from_camera = Eigen::Isometry3d::Identity();
  vo::StereoGeometry geometry;  // the rectified pair's, as the VO sees it
  RunOptions options;
};

// How long a live pair may be late before the frames are a camera gap: two missing pairs in a row. One lost
// pair is not one: its successor comes two periods after the last pair, and a timeout of two periods would
// call it lost or not by the jitter.
std::chrono::milliseconds camera_gap_timeout(double frame_rate_hz);

// A KITTI or ASL folder, vision only.
rig::RigConfig dataset_rig(rig::SourceKind kind, const std::filesystem::path& folder);
// An ASL folder; a ravon recording (one with the rig.yaml that ravon-record copies) replays as its live
// run had it: the recording is the source, the recorded can0 its odometry (when the rig had CAN), and the
// rig's extrinsics, wheels, time, VO, filter and DDS settings hold. Other folders: dataset_rig.
hal::Result<rig::RigConfig> asl_rig(const std::filesystem::path& folder);

// Opens the source and starts the odometry feed: from the rig's CAN side, or, when `dds_odometry_topic`
// is given, from that ROS 2 odometry topic over DDS (another computer's ravon-odom-node) instead; a finite
// source then plays in real time (RunOptions::real_time), as that odometry comes. A pan/tilt unit is read
// from the rig's CAN side (odometry_input::make_rig_sources), or from the simulated world's; `head_timing`
// picks how each frame's head pose is taken (kLastBefore only to measure that misuse).
hal::Result<Setup> open_rig(
    const rig::RigConfig& rig, const std::optional<std::string>& dds_odometry_topic = std::nullopt,
    odometry_input::HeadTiming head_timing = odometry_input::HeadTiming::kInterpolate);

// Joins the DDS domain as the setup's enclave (or unsecured, with a warning), unless it already has; a
// secured run calls it at start, so that a bad keystore stops the program there.
hal::Status join_dds(Setup& setup);

// The publisher of the rig's dds section, on the setup's participant (made here when the odometry did not
// need one).
hal::Result<drivers::dds::VoPublisher> open_vo_publisher(Setup& setup, const rig::DdsConfig& dds);
// The device clocks' health (dds.time_health_topic), on the same participant.
hal::Result<drivers::dds::TimeHealthPublisher> open_time_health_publisher(Setup& setup,
                                                                          const rig::DdsConfig& dds);
// The local map's publisher (dds.map_topic), on the same participant.
hal::Result<drivers::dds::OccupancyGridPublisher> open_map_publisher(Setup& setup, const rig::DdsConfig& dds);

}  // namespace ravon::apps
