#include "drivers/aravis/rig_config.hpp"
#include "drivers/aravis/statistics.hpp"

namespace ravon::aravis {

const char* to_string(Side side) {
  return side == Side::kLeft ? "left" : "right";
}

const char* to_string(ConnectionState state) {
  switch (state) {
    case ConnectionState::kDisconnected:
      return "disconnected";
    case ConnectionState::kStreaming:
      return "streaming";
    case ConnectionState::kLost:
      return "lost";
  }
  return "unknown";
}

}  // namespace ravon::aravis
