#include "mocks/can/simulated_vehicle_bus.hpp"

#include "mocks/can/dsp_emitter.hpp"
#include "mocks/can/ptu_emitter.hpp"

namespace ravon::mocks::can {
namespace {

constexpr std::size_t kDspFramesPerSample = 3;
constexpr std::size_t kPtuFramesPerSample = 2;

}  // namespace

std::unique_ptr<ScriptedCanBus> simulated_vehicle_bus(std::span<const hal::WheelSample> wheels,
                                                      std::span<const hal::HeadJointSample> head,
                                                      std::uint32_t bitrate) {
  auto bus = std::make_unique<ScriptedCanBus>(kDspFramesPerSample * wheels.size() +
                                              kPtuFramesPerSample * head.size() + 1);
  DspEmitter dsp(*bus, bitrate);
  PtuEmitter unit(*bus, bitrate);
  auto report = head.begin();
  for (const hal::WheelSample& sample : wheels) {
    for (; report != head.end() && report->stamps.host_arrival <= sample.stamps.host_arrival; ++report)
      unit.emit(*report);
    dsp.emit(sample);
  }
  for (; report != head.end(); ++report) unit.emit(*report);
  bus->finish();
  return bus;
}

}  // namespace ravon::mocks::can
