#include "replay/pipeline_replay.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "drivers/can/wheel_odometry.hpp"
#include "mocks/can/scripted_can_bus.hpp"
#include "mocks/recording/output_files.hpp"
#include "mocks/recording/recording_csv.hpp"
#include "mocks/recording/recording_reader.hpp"
#include "mocks/sim/world.hpp"
#include "replay/can_player.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::replay {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// Decodes the mock bus's frames into wheel samples and odometry until the bus ends.
void decode_wheels(hal::CanBus& bus, const PipelineOptions& options,
                   std::optional<drivers::can::WheelOdometry>& odometry, PipelineResult& result,
                   const std::atomic<bool>& done) {
  drivers::can::DspDecoder decoder(options.decoder);
  while (!done) {
    auto frame = bus.receive(50ms);
    if (!frame) {
      if (frame.error().code == hal::ErrorCode::kEndOfStream ||
          frame.error().code == hal::ErrorCode::kStopped)
        return;
      continue;
    }
    ++result.can_frames;
    const auto decoded = decoder.push(*frame);
    if (!decoded.sample) continue;
    ++result.wheel_samples;
    if (odometry) result.wheel_odometry.push_back(odometry->update(*decoded.sample));
  }
}

hal::StampedPose planar(const hal::OdometrySample& sample) {
  const double c = std::cos(sample.pose.yaw);
  const double s = std::sin(sample.pose.yaw);
  return {mocks::recording::recording_time_ns(sample.stamps),
          {{c, -s, 0, s, c, 0, 0, 0, 1}, {sample.pose.x, sample.pose.y, 0}}};
}

}  // namespace

hal::Result<PipelineResult> replay_pipeline(const fs::path& recording, const PipelineOptions& options,
                                            const std::atomic<bool>* stop) {
  const auto started = std::chrono::steady_clock::now();
  auto reader = mocks::recording::RecordingReader::open(recording);
  if (!reader) return tl::unexpected(reader.error());
  std::vector<hal::CanFrame> can_frames;
  if (reader->has_stream("can0")) {
    auto frames = reader->can_frames();
    if (!frames) return tl::unexpected(frames.error());
    can_frames = std::move(*frames);
  }
  const mocks::dataset::PlaybackOptions playback{
      options.real_time ? mocks::dataset::Pacing::kRealTime : mocks::dataset::Pacing::kAsFastAsRead,
      options.speed};
  auto camera = mocks::recording::open_recording_camera(reader->root(), playback);
  if (!camera) return tl::unexpected(camera.error());
  auto odometry_vo = vo::StereoOdometry::create((*camera)->dataset().calibration, options.vo);
  if (!odometry_vo) return tl::unexpected(odometry_vo.error());
  std::optional<drivers::can::WheelOdometry> wheel_odometry;
  if (options.wheels) {
    auto created = drivers::can::WheelOdometry::create(*options.wheels);
    if (!created) return tl::unexpected(created.error());
    wheel_odometry = std::move(*created);
  }

  PipelineResult result;
  mocks::can::ScriptedCanBus bus(can_frames.size() + 1);
  if (auto status = bus.start(); !status) return tl::unexpected(status.error());
  std::optional<CanPlayer> player;
  if (options.real_time) {
    // The CAN frames start with the first pair: both keep their recorded offsets from the same start.
    player.emplace(can_frames, options.speed, [&bus](const hal::CanFrame& frame) -> hal::Status {
      bus.push_frame(frame);
      return {};
    });
  } else {
    bus.push_burst(can_frames);
    bus.finish();
  }
  std::atomic<bool> done{false};
  std::thread decoder_thread([&] { decode_wheels(bus, options, wheel_odometry, result, done); });
  if (auto status = (*camera)->start(); !status) {
    done = true;
    decoder_thread.join();
    return tl::unexpected(status.error());
  }
  if (player) player->play(std::chrono::steady_clock::now());

  const Eigen::Isometry3d vehicle_from_camera = odometry_vo->vehicle_from_camera();
  const Eigen::Isometry3d camera_from_vehicle = vehicle_from_camera.inverse();
  const auto stopped = [stop] { return stop != nullptr && stop->load(); };
  while (!stopped()) {
    auto frame = (*camera)->receive(100ms);
    if (!frame) {
      const hal::ErrorCode code = frame.error().code;
      if (code == hal::ErrorCode::kEndOfStream) break;
      if (code == hal::ErrorCode::kTimeout) continue;
      ++result.read_errors;
      spdlog::warn("{}", frame.error().message);
      continue;
    }
    const vo::StepResult step = odometry_vo->step(*frame);
    result.poses.push_back({mocks::recording::recording_time_ns(frame->left.stamps), frame->sequence, step.ok,
                            step.camera_pose, vehicle_from_camera * step.camera_pose * camera_from_vehicle});
  }
  (*camera)->stop();
  if (player) {
    if (stopped()) player->stop();
    player->wait();
    bus.finish();
  }
  if (stopped()) done = true;
  decoder_thread.join();
  bus.stop();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

hal::Status write_trajectories(const PipelineResult& result, const fs::path& folder) {
  if (auto status = mocks::recording::create_folders(folder); !status) return status;
  std::string text(
      "# ravon-replay VO: world_from_vehicle, the vehicle's axes (x forward, y left, z up) through the "
      "recording's T_BS; world: the vehicle at the first pair\n");
  text += mocks::recording::kTumHeader;
  for (const ReplayedPose& pose : result.poses) {
    mocks::recording::format_tum_row({pose.t_ns, mocks::sim::to_rigid_transform(pose.vehicle_pose)}, text);
  }
  const auto bytes = [](const std::string& s) {
    return std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  };
  if (auto status = mocks::recording::write_file_atomically(folder / "vo_tum.txt", bytes(text)); !status)
    return status;
  if (result.wheel_odometry.empty()) return {};
  text =
      "# wheel odometry: odom_from_vehicle, the vehicle's axes (x forward, y left, z up), planar (z = 0)\n";
  text += mocks::recording::kTumHeader;
  for (const hal::OdometrySample& sample : result.wheel_odometry) {
    mocks::recording::format_tum_row(planar(sample), text);
  }
  return mocks::recording::write_file_atomically(folder / "wheel_tum.txt", bytes(text));
}

}  // namespace ravon::replay
