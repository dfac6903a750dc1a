#include "mocks/can/playback_bus.hpp"

#include "mocks/recording/recording_reader.hpp"

namespace ravon::mocks::can {

std::unique_ptr<ScriptedCanBus> playback_bus(std::span<const hal::CanFrame> frames) {
  auto bus = std::make_unique<ScriptedCanBus>(frames.size() + 1);
  bus->push_burst(frames);
  bus->finish();
  return bus;
}

hal::Result<std::unique_ptr<ScriptedCanBus>> recording_bus(const std::filesystem::path& recording) {
  auto reader = recording::RecordingReader::open(recording);
  if (!reader) return tl::unexpected(reader.error());
  auto frames = reader->can_frames();
  if (!frames) return tl::unexpected(frames.error());
  return playback_bus(*frames);
}

}  // namespace ravon::mocks::can
