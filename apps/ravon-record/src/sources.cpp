#include "record/sources.hpp"

#include <chrono>
#include <thread>

#include "drivers/aravis/stereo_camera.hpp"
#include "drivers/can/slcan_bus.hpp"
#include "drivers/can/socketcan_bus.hpp"
#include "fake_stereo/synthetic_stereo_source.hpp"
#include "mocks/can/playback_bus.hpp"
#include "mocks/can/sim_wheel_geometry.hpp"
#include "mocks/can/simulated_vehicle_bus.hpp"
#include "mocks/dataset/euroc.hpp"
#include "mocks/dataset/kitti.hpp"
#include "mocks/dataset/opencv_stereo_calibration.hpp"
#include "mocks/dataset/text.hpp"
#include "mocks/recording/recording_reader.hpp"
#include "mocks/sim/stereo_camera.hpp"
#include "mocks/sim/world.hpp"
#include "rig/simulated_rig.hpp"

namespace ravon::record {
namespace {

namespace fs = std::filesystem;

hal::Result<mocks::dataset::AslCameraSensor> read_asl_sensor(const fs::path& file) {
  auto text = mocks::dataset::read_text_file(file);
  if (!text) return tl::unexpected(text.error());
  return mocks::dataset::parse_asl_camera_yaml(*text, file.string());
}

// A recording's (or any file's) CAN frames on a mock bus, played as fast as they are read.
hal::Result<std::unique_ptr<hal::CanBus>> replay_bus(const fs::path& recording) {
  auto bus = mocks::can::recording_bus(recording);
  if (!bus) return tl::unexpected(bus.error());
  return std::unique_ptr<hal::CanBus>(std::move(*bus));
}

// The simulated DSP's frames for every wheel sample of the drive and, when the head moves, the unit's for
// every report, on one mock bus as on the vehicle.
std::unique_ptr<hal::CanBus> sim_vehicle_bus(const mocks::sim::SimWorld& world, std::uint32_t bitrate) {
  std::span<const hal::HeadJointSample> head;
  if (world.config().head.profile != mocks::sim::HeadProfile::kFixed) head = world.head().samples();
  return mocks::can::simulated_vehicle_bus(world.wheels().samples(), head, bitrate);
}

// Pre-generated synthetic pairs served in turn at a fixed rate on the wall clock.
class PacedSyntheticCamera final : public hal::StereoCamera {
 public:
  PacedSyntheticCamera(std::vector<hal::StereoFrame> pairs, double rate_hz, std::size_t frames)
      : pairs_(std::move(pairs)), period_(std::chrono::duration<double>(1.0 / rate_hz)), frames_(frames) {}

  hal::Status start() override {
    started_ = Clock::now();
    running_ = true;
    return {};
  }
  void stop() override { running_ = false; }
  hal::Result<hal::StereoFrame> receive(std::chrono::milliseconds timeout) override {
    if (!running_) return hal::make_error(hal::ErrorCode::kStopped, "synthetic camera is not started");
    if (next_ >= frames_) return hal::make_error(hal::ErrorCode::kEndOfStream, "synthetic camera ended");
    const auto due =
        started_ + std::chrono::duration_cast<Clock::duration>(period_ * static_cast<double>(next_));
    if (due > Clock::now() + timeout) {
      std::this_thread::sleep_for(timeout);
      return hal::make_error(hal::ErrorCode::kTimeout, "no synthetic pair due");
    }
    std::this_thread::sleep_until(due);
    hal::StereoFrame pair = pairs_[next_ % pairs_.size()];  // the images are shared, not copied
    const auto host_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::system_clock::now().time_since_epoch())
                             .count();
    const auto device_ns = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(due - started_).count());
    for (hal::CameraFrame* side : {&pair.left, &pair.right}) {
      side->stamps.device = {device_ns, 1'000'000'000, 64};
      side->stamps.host_arrival.ns = host_ns;
      side->stamps.system.reset();
      side->frame_id = next_;
    }
    pair.sequence = next_++;
    ++statistics_.frames;
    return pair;
  }
  hal::CameraStatistics statistics() const override { return statistics_; }

 private:
  using Clock = std::chrono::steady_clock;
  std::vector<hal::StereoFrame> pairs_;
  std::chrono::duration<double> period_;
  std::size_t frames_;
  std::size_t next_ = 0;
  bool running_ = false;
  Clock::time_point started_;
  hal::CameraStatistics statistics_;
};

}  // namespace

hal::Result<hal::StereoCalibration> load_calibration(const rig::CalibrationFile& file) {
  switch (file.format) {
    case rig::CalibrationFormat::kOpenCv:
      return mocks::dataset::load_opencv_stereo_calibration(file.path);
    case rig::CalibrationFormat::kAsl: {
      auto root = mocks::dataset::find_asl_root(file.path);
      if (!root) return tl::unexpected(root.error());
      auto left = read_asl_sensor(*root / "cam0" / "sensor.yaml");
      if (!left) return tl::unexpected(left.error());
      auto right = read_asl_sensor(*root / "cam1" / "sensor.yaml");
      if (!right) return tl::unexpected(right.error());
      return mocks::dataset::stereo_calibration_from_asl(*left, *right);
    }
    case rig::CalibrationFormat::kKitti: {
      auto text = mocks::dataset::read_text_file(file.path);
      if (!text) return tl::unexpected(text.error());
      auto projections = mocks::dataset::parse_kitti_calib(*text, file.path.string());
      if (!projections) return tl::unexpected(projections.error());
      return mocks::dataset::kitti_stereo_calibration(*projections, file.width, file.height,
                                                      file.path.string());
    }
  }
  return hal::make_error(hal::ErrorCode::kConfig, "unknown calibration format");
}

hal::Result<std::unique_ptr<hal::CanBus>> open_can_bus(const rig::CanConfig& can) {
  switch (can.backend) {
    case rig::CanBackend::kSocketCan:
      return std::unique_ptr<hal::CanBus>(std::make_unique<drivers::can::SocketCanBus>(can.socketcan));
    case rig::CanBackend::kSlcan:
      return std::unique_ptr<hal::CanBus>(std::make_unique<drivers::can::SlcanBus>(can.slcan));
    case rig::CanBackend::kMock:
      if (can.replay) return replay_bus(*can.replay);
      return hal::make_error(hal::ErrorCode::kConfig,
                             "can.backend mock records the simulated DSP (source kind sim) or can.replay");
    case rig::CanBackend::kNone:
      return std::unique_ptr<hal::CanBus>();
  }
  return hal::make_error(hal::ErrorCode::kConfig, "unknown CAN backend");
}

hal::Result<RecordSources> open_rig_sources(const rig::RigConfig& rig, const fs::path& rig_file) {
  RecordSources sources;
  sources.wheels = rig.wheels;
  sources.decoder = rig.can.decoder;
  sources.copies.push_back(rig_file);
  const bool mock_sim_bus = rig.source.kind == rig::SourceKind::kSim &&
                            rig.can.backend == rig::CanBackend::kMock && !rig.can.replay;
  switch (rig.source.kind) {
    case rig::SourceKind::kSim: {
      auto world = mocks::sim::SimWorld::create(rig.source.sim);
      if (!world) return tl::unexpected(world.error());
      std::shared_ptr<mocks::sim::SimWorld> shared = std::move(*world);
      sources.calibration = shared->calibration();
      if (mock_sim_bus) sources.can = sim_vehicle_bus(*shared, rig.can.mock_bitrate);
      sources.camera = std::make_unique<mocks::sim::SimStereoCamera>(shared, mocks::sim::Playback::kPaced);
      sources.description = "simulated world (" + rig.name + ")";
      break;
    }
    case rig::SourceKind::kGige: {
      auto camera = aravis::AravisStereoCamera::open(*rig.cameras);
      if (!camera) return tl::unexpected(camera.error());
      sources.camera = std::move(*camera);
      sources.description = "GigE cameras " + rig.cameras->left.id + " and " + rig.cameras->right.id;
      break;
    }
    case rig::SourceKind::kKitti:
    case rig::SourceKind::kAsl:
    case rig::SourceKind::kRecording: {
      auto camera = mocks::recording::open_recording_camera(rig.source.folder,
                                                            {mocks::dataset::Pacing::kRealTime, 1.0});
      if (!camera) return tl::unexpected(camera.error());
      sources.calibration = (*camera)->dataset().calibration;
      sources.camera = std::move(*camera);
      sources.description = rig.source.folder.string();
      break;
    }
  }
  if (rig.calibration) {
    auto calibration = load_calibration(*rig.calibration);
    if (!calibration) return tl::unexpected(calibration.error());
    sources.calibration = *calibration;
    if (rig.calibration->path != rig_file) sources.copies.push_back(rig.calibration->path);
  } else if (rig.source.kind == rig::SourceKind::kGige) {
    return hal::make_error(hal::ErrorCode::kConfig, rig_file.string() + ": gige cameras need a calibration");
  }
  // The recording's sensor.yaml T_BS is then the vehicle's, as ASL readers expect it, not the calibration
  // file's body frame (identity for an OpenCV stereo calibration).
  if (rig.vehicle_from_camera) sources.calibration.body_from_left = *rig.vehicle_from_camera;
  if (!mock_sim_bus) {
    auto bus = open_can_bus(rig.can);
    if (!bus) return tl::unexpected(bus.error());
    sources.can = std::move(*bus);
  }
  return sources;
}

hal::Result<RecordSources> open_sim_sources(const mocks::sim::SimConfig& config, bool paced) {
  auto world = mocks::sim::SimWorld::create(config);
  if (!world) return tl::unexpected(world.error());
  std::shared_ptr<mocks::sim::SimWorld> shared = std::move(*world);
  RecordSources sources;
  sources.calibration = shared->calibration();
  sources.wheels = mocks::can::wheel_geometry_of(config.wheels);
  sources.can = sim_vehicle_bus(*shared, 500'000);
  sources.camera = std::make_unique<mocks::sim::SimStereoCamera>(
      shared, paced ? mocks::sim::Playback::kPaced : mocks::sim::Playback::kAsFastAsRead);
  sources.description = std::string("simulated world, scenario ") + mocks::sim::to_string(config.scenario);
  sources.rig_yaml = rig::simulated_rig_yaml(config);
  return sources;
}

hal::Result<RecordSources> open_synthetic_sources(const SyntheticSourceOptions& options) {
  if (options.width <= 0 || options.height <= 0 || options.rate_hz <= 0 || options.distinct == 0) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "synthetic source: size, rate and pairs must be positive");
  }
  fake_stereo::SyntheticStereoSource generator(
      {options.width, options.height, options.distinct, options.rate_hz, 1'000'000'000});
  if (auto status = generator.start(); !status) return tl::unexpected(status.error());
  std::vector<hal::StereoFrame> pairs;
  for (std::size_t i = 0; i < options.distinct; ++i) {
    auto pair = generator.receive(std::chrono::milliseconds(0));
    if (!pair) return tl::unexpected(pair.error());
    pairs.push_back(std::move(*pair));
  }
  RecordSources sources;
  // A plain pinhole pair of the image size: the throughput check needs a calibration, not a real one.
  const double focal = options.width * 0.6;
  sources.calibration.left = {options.width,
                              options.height,
                              focal,
                              focal,
                              (options.width - 1) / 2.0,
                              (options.height - 1) / 2.0,
                              hal::DistortionModel::kNone,
                              {}};
  sources.calibration.right = sources.calibration.left;
  sources.calibration.right_from_left.translation = {-0.5, 0, 0};
  sources.calibration.rectified = true;
  sources.camera = std::make_unique<PacedSyntheticCamera>(std::move(pairs), options.rate_hz, options.frames);
  sources.description = "synthetic " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                        " Mono8 pairs at " + std::to_string(options.rate_hz) + " Hz";
  return sources;
}

}  // namespace ravon::record
