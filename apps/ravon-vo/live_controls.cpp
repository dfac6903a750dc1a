#include "live_controls.hpp"

namespace ravon::apps {

void LiveControls::on_key(int key) {
  if (key < 0) return;
  switch (key & 0xff) {
    case kPause:
      paused_ = !paused_;
      steps_ = 0;
      break;
    case kStep:
      paused_ = true;
      ++steps_;
      break;
    case kSnapshot:
      snapshot_ = true;
      break;
    default:
      break;
  }
}

bool LiveControls::hold() {
  if (!paused_) return false;
  if (steps_ > 0) {
    --steps_;
    return false;
  }
  return true;
}

bool LiveControls::take_snapshot() {
  const bool asked = snapshot_;
  snapshot_ = false;
  return asked;
}

}  // namespace ravon::apps
