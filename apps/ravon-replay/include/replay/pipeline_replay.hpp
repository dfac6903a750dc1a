#pragma once
// A recording played through the mocks into the odometry pipeline: the images through the recording's
// playback camera (original device and host stamps), the CAN frames through a mock bus into the DSP
// decoder and the wheel odometry, and every pair through vo::StereoOdometry. In real time (the images
// and the CAN frames both keep their recorded spacing, from one start) or as fast as possible.
#include <Eigen/Geometry>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/wheel_geometry.hpp"
#include "hal/odometry.hpp"
#include "hal/result.hpp"
#include "vo/params.hpp"

namespace ravon::replay {

struct PipelineOptions {
  bool real_time = false;
  double speed = 1.0;  // real time only: 2.0 plays twice as fast
  vo::OdometryParams vo;
  // Absent: no wheel odometry (the wheel samples are still decoded and counted).
  std::optional<drivers::can::WheelGeometry> wheels;
  drivers::can::DspDecoderConfig decoder;
};

struct ReplayedPose {
  std::int64_t t_ns = 0;  // the pair's recording time (cam0/data.csv)
  std::uint64_t sequence = 0;
  bool ok = false;
  Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();  // world_from_left camera
  // world_from_vehicle through the recording's T_BS, in the wheel odometry's axes; world: the vehicle at
  // the first pair
  Eigen::Isometry3d vehicle_pose = Eigen::Isometry3d::Identity();
};

struct PipelineResult {
  std::vector<ReplayedPose> poses;
  std::vector<hal::OdometrySample> wheel_odometry;
  std::uint64_t wheel_samples = 0;
  std::uint64_t can_frames = 0;
  std::uint64_t read_errors = 0;  // pairs that could not be read (named in the log)
  double seconds = 0;
};

// `stop` (may be null) ends the replay early, as Ctrl-C does.
hal::Result<PipelineResult> replay_pipeline(const std::filesystem::path& recording,
                                            const PipelineOptions& options,
                                            const std::atomic<bool>* stop = nullptr);

// vo_tum.txt (the left camera's poses, camera axes) and, when there is wheel odometry, wheel_tum.txt (the
// vehicle's, planar, z = 0); each says its frame in its header.
hal::Status write_trajectories(const PipelineResult& result, const std::filesystem::path& folder);

}  // namespace ravon::replay
