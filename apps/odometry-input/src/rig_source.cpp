#include "odometry_input/rig_source.hpp"

#include <algorithm>

#include "drivers/can/slcan_bus.hpp"
#include "drivers/can/socketcan_bus.hpp"
#include "mocks/can/playback_bus.hpp"
#include "mocks/can/simulated_vehicle_bus.hpp"
#include "mocks/recording/recording_reader.hpp"

namespace ravon::odometry_input {
namespace {

constexpr std::size_t kDspFramesPerSample = 3;

hal::Result<RigSource> finite(hal::Result<std::unique_ptr<CanSource>> source, std::size_t samples) {
  if (!source) return tl::unexpected(source.error());
  return RigSource{std::move(*source), samples};
}

hal::Result<RigSource> replay_recording(const rig::RigConfig& rig, const std::filesystem::path& folder) {
  auto reader = mocks::recording::RecordingReader::open(folder);
  if (!reader) return tl::unexpected(reader.error());
  auto frames = reader->can_frames();
  if (!frames) return tl::unexpected(frames.error());
  return finite(replay_source(*frames, *rig.wheels, rig.time.dsp_clock, rig.can.decoder),
                frames->size() / kDspFramesPerSample + 1);
}

}  // namespace

hal::Result<std::unique_ptr<CanSource>> replay_source(std::span<const hal::CanFrame> frames,
                                                      const drivers::can::WheelGeometry& geometry,
                                                      const timesync::ClockMapperConfig& clock,
                                                      const drivers::can::DspDecoderConfig& decoder) {
  return CanSource::create(mocks::can::playback_bus(frames), geometry, clock, decoder);
}

hal::Result<std::unique_ptr<CanSource>> sim_dsp_source(std::span<const hal::WheelSample> samples,
                                                       const drivers::can::WheelGeometry& geometry,
                                                       const timesync::ClockMapperConfig& clock,
                                                       std::uint32_t bitrate) {
  return CanSource::create(mocks::can::simulated_vehicle_bus(samples, {}, bitrate), geometry, clock);
}

hal::Result<RigSource> make_rig_source(const rig::RigConfig& rig,
                                       const mocks::sim::WheelSimulator* world_wheels) {
  const rig::CanConfig& can = rig.can;
  if (can.backend == rig::CanBackend::kNone) return RigSource{};
  if (!rig.wheels) {
    return hal::make_error(
        hal::ErrorCode::kConfig,
        std::string(rig.name) + ": can.backend " + rig::to_string(can.backend) + " needs the wheels section");
  }
  switch (can.backend) {
    case rig::CanBackend::kSocketCan: {
      auto source = CanSource::create(std::make_unique<drivers::can::SocketCanBus>(can.socketcan),
                                      *rig.wheels, rig.time.dsp_clock, can.decoder);
      if (!source) return tl::unexpected(source.error());
      return RigSource{std::move(*source), 0};
    }
    case rig::CanBackend::kSlcan: {
      auto source = CanSource::create(std::make_unique<drivers::can::SlcanBus>(can.slcan), *rig.wheels,
                                      rig.time.dsp_clock, can.decoder);
      if (!source) return tl::unexpected(source.error());
      return RigSource{std::move(*source), 0};
    }
    case rig::CanBackend::kMock:
      break;
    case rig::CanBackend::kNone:
      return RigSource{};
  }
  if (can.replay) return replay_recording(rig, *can.replay);
  if (rig.source.kind == rig::SourceKind::kRecording) return replay_recording(rig, rig.source.folder);
  if (rig.source.kind == rig::SourceKind::kSim) {
    if (world_wheels == nullptr) {
      return hal::make_error(
          hal::ErrorCode::kConfig,
          rig.name + ": can.backend mock on the simulation needs the simulated world's DSP");
    }
    const auto& samples = world_wheels->samples();
    return finite(sim_dsp_source(samples, *rig.wheels, rig.time.dsp_clock, can.mock_bitrate), samples.size());
  }
  return hal::make_error(hal::ErrorCode::kConfig,
                         rig.name +
                             ": can.backend mock needs can.replay, or a sim or recording source, not " +
                             rig::to_string(rig.source.kind));
}

FeedConfig feed_config_of(const RigSource& source) {
  FeedConfig config;
  config.history.capacity = std::max(config.history.capacity, source.finite_samples + 1);
  return config;
}

PriorConfig prior_config_of(const rig::RigConfig& rig) {
  PriorConfig config;
  config.uncertainty = rig.filter.odometry_uncertainty;
  return config;
}

}  // namespace ravon::odometry_input
