#include "fake_stereo/adapter_sender.hpp"

namespace ravon::fake_stereo {

void send_due(mocks::can::SlcanPtyAdapter& adapter, std::span<const hal::CanFrame> frames,
              AdapterCounters& counters) {
  if (!adapter.channel_open()) {
    counters.channel_closed += frames.size();
    return;
  }
  for (const hal::CanFrame& frame : frames) {
    if (adapter.send(frame)) {
      ++counters.sent;
    } else {
      ++counters.refused;
    }
  }
}

}  // namespace ravon::fake_stereo
