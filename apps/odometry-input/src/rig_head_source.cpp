#include "odometry_input/rig_head_source.hpp"

#include <vector>

#include "drivers/can/dsp_protocol.hpp"
#include "drivers/can/ptu_protocol.hpp"
#include "drivers/can/shared_can_bus.hpp"
#include "drivers/can/slcan_bus.hpp"
#include "drivers/can/socketcan_bus.hpp"
#include "mocks/can/playback_bus.hpp"
#include "mocks/recording/recording_reader.hpp"

namespace ravon::odometry_input {
namespace {

namespace dsp = drivers::can::dsp;
namespace ptu = drivers::can::ptu;

constexpr std::size_t kPtuFramesPerSample = 2;

hal::Result<RigHeadSource> head_of(hal::Result<std::unique_ptr<HeadSource>> source, std::size_t samples) {
  if (!source) return tl::unexpected(source.error());
  return RigHeadSource{std::move(*source), samples};
}

// The unit's frames among the recording's can0 (none there: the feed ends empty, every frame is flagged).
hal::Result<RigHeadSource> replayed_head(const rig::RigConfig& rig) {
  const std::filesystem::path& folder = rig.can.replay ? *rig.can.replay : rig.source.folder;
  auto reader = mocks::recording::RecordingReader::open(folder);
  if (!reader) return tl::unexpected(reader.error());
  auto frames = reader->can_frames();
  if (!frames) return tl::unexpected(frames.error());
  return head_of(HeadSource::create(mocks::can::playback_bus(*frames), rig.time.ptu_clock),
                 frames->size() / kPtuFramesPerSample + 1);
}

hal::Result<RigSources> shared_slcan(const rig::RigConfig& rig) {
  auto shared = drivers::can::SharedCanBus::create(std::make_unique<drivers::can::SlcanBus>(rig.can.slcan));
  if (!shared) return tl::unexpected(shared.error());
  auto odometry =
      CanSource::create((*shared)->endpoint({dsp::kWheelTicksId, dsp::kSteeringId, dsp::kTimeStatusId}),
                        *rig.wheels, rig.time.dsp_clock, rig.can.decoder);
  if (!odometry) return tl::unexpected(odometry.error());
  auto head =
      HeadSource::create((*shared)->endpoint({ptu::kJointAnglesId, ptu::kTimeStampId}), rig.time.ptu_clock);
  if (!head) return tl::unexpected(head.error());
  return RigSources{{std::move(*odometry), 0}, {std::move(*head), 0}};
}

}  // namespace

hal::Result<RigSources> make_rig_sources(const rig::RigConfig& rig,
                                         const mocks::sim::WheelSimulator* world_wheels,
                                         const mocks::sim::HeadSimulator* world_head) {
  const bool sim = rig.source.kind == rig::SourceKind::kSim;
  if (!rig.head && world_head == nullptr) {
    auto odometry = make_rig_source(rig, world_wheels);
    if (!odometry) return tl::unexpected(odometry.error());
    return RigSources{std::move(*odometry), {}};
  }
  if (sim && world_head == nullptr) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           rig.name + ": a pan/tilt unit on the simulation needs the simulated world's unit");
  }
  if (!sim && rig.can.backend == rig::CanBackend::kSlcan) return shared_slcan(rig);

  auto odometry = make_rig_source(rig, world_wheels);
  if (!odometry) return tl::unexpected(odometry.error());
  RigSources sources{std::move(*odometry), {}};
  hal::Result<RigHeadSource> head = [&]() -> hal::Result<RigHeadSource> {
    if (sim) {
      const auto& samples = world_head->samples();
      return head_of(sim_ptu_source(samples, rig.time.ptu_clock, rig.can.mock_bitrate), samples.size());
    }
    switch (rig.can.backend) {
      case rig::CanBackend::kSocketCan:
        return head_of(HeadSource::create(std::make_unique<drivers::can::SocketCanBus>(rig.can.socketcan),
                                          rig.time.ptu_clock),
                       0);
      case rig::CanBackend::kMock:
        return replayed_head(rig);
      case rig::CanBackend::kSlcan:
      case rig::CanBackend::kNone:
        break;
    }
    return hal::make_error(hal::ErrorCode::kConfig,
                           rig.name + ": head: the pan/tilt unit is read from CAN; can.backend is none");
  }();
  if (!head) return tl::unexpected(head.error());
  sources.head = std::move(*head);
  return sources;
}

}  // namespace ravon::odometry_input
