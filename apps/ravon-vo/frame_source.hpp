#pragma once
// Where ravon-vo's frames come from: a KITTI sequence, an ASL/EuRoC folder, or the simulated world.
// Each frame carries its ground-truth pose when the source has one, in the frame the estimate is
// compared in (KITTI: the left camera; EuRoC and the simulator: the vehicle/body).
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "hal/calibration.hpp"
#include "hal/result.hpp"
#include "hal/stereo_frame.hpp"

namespace ravon::apps {

enum class TruthFrame { kLeftCamera, kVehicle };

struct SourceFrame {
  hal::StereoFrame stereo;
  std::int64_t t_ns = 0;
  std::optional<Eigen::Isometry3d> truth;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual const hal::StereoCalibration& calibration() const = 0;
  virtual TruthFrame truth_frame() const = 0;
  virtual std::size_t frame_count() const = 0;
  virtual std::string description() const = 0;
  // kEndOfStream after the last frame.
  virtual hal::Result<SourceFrame> next() = 0;
};

hal::Result<std::unique_ptr<FrameSource>> open_dataset(const std::filesystem::path& folder);
hal::Result<std::unique_ptr<FrameSource>> open_simulation(const std::string& scenario,
                                                          double disturber_share);

}  // namespace ravon::apps
