#pragma once
// Where ravon-vo's frames come from: a KITTI sequence, an ASL/EuRoC folder, the simulated world (finite
// sources), or a stereo camera (live: GigE Vision through Aravis, or any hal::StereoCamera).
// Each frame carries its ground-truth pose when the source has one, in the frame the estimate is
// compared in (KITTI: the left camera; EuRoC and the simulator: the vehicle/body).
#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "hal/calibration.hpp"
#include "hal/pan_tilt_chain.hpp"
#include "hal/result.hpp"
#include "hal/stereo_camera.hpp"
#include "hal/stereo_frame.hpp"
#include "mocks/sim/config.hpp"
#include "mocks/sim/head.hpp"
#include "mocks/sim/wheels.hpp"

namespace ravon::apps {

enum class TruthFrame { kLeftCamera, kVehicle };

// How a source's stamps are to be read.
enum class SourceClock {
  kDataset,    // t_ns is the dataset's own stamp; nothing to map
  kSimulated,  // device and host stamps of the simulated clocks: mapped, but not on this host's clock
  kLive,       // device stamps and host arrival on this host's system clock: mapped; latency is real
};

struct SourceFrame {
  hal::StereoFrame stereo;
  std::int64_t t_ns = 0;
  std::optional<Eigen::Isometry3d> truth;
  // A dataset's or recording's pair whose images could not be read: which file and why. Such a frame has
  // no images, only its stamp, and goes on as a lost frame.
  std::optional<std::string> unreadable;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual const hal::StereoCalibration& calibration() const = 0;
  virtual TruthFrame truth_frame() const = 0;
  virtual std::size_t frame_count() const = 0;  // 0: unbounded (live)
  virtual std::string description() const = 0;
  virtual SourceClock clock() const { return SourceClock::kDataset; }
  bool live() const { return clock() == SourceClock::kLive; }
  virtual hal::Status start() { return {}; }
  virtual void stop() {}
  virtual hal::CameraStatistics statistics() const { return {}; }
  // The simulated world's encoder DSP, for the odometry that goes with its frames; null elsewhere.
  virtual const mocks::sim::WheelSimulator* simulated_wheels() const { return nullptr; }
  // The simulated world's pan/tilt unit and its chain on the vehicle (it moves unless its profile is
  // fixed); null elsewhere.
  virtual const mocks::sim::HeadSimulator* simulated_head() const { return nullptr; }
  virtual const hal::PanTiltChain* simulated_head_chain() const { return nullptr; }
  // kEndOfStream after the last frame; live sources: kTimeout when no pair came in their receive timeout.
  virtual hal::Result<SourceFrame> next() = 0;
};

hal::Result<std::unique_ptr<FrameSource>> open_dataset(const std::filesystem::path& folder);
hal::Result<std::unique_ptr<FrameSource>> open_simulation(const std::string& scenario,
                                                          double disturber_share);
hal::Result<std::unique_ptr<FrameSource>> open_simulation(const mocks::sim::SimConfig& config);
// A live camera pair; `receive_timeout` bounds each next().
std::unique_ptr<FrameSource> open_camera(std::unique_ptr<hal::StereoCamera> camera,
                                         const hal::StereoCalibration& calibration, std::string description,
                                         std::chrono::milliseconds receive_timeout);

}  // namespace ravon::apps
