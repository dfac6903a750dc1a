#pragma once
// The live view repaints at most at a display's rate, as SLAM viewers do (ORB-SLAM's runs at 30 Hz): a
// source played faster than that (a dataset as fast as the VO goes) would spend the output stage's CPU on
// pictures nobody sees, taken from the VO on a small computer. A live camera at 10-30 Hz gets every frame.
#include <cstdint>

namespace ravon::apps {

class RepaintLimit {
 public:
  static constexpr std::int64_t kMinPeriodNs = 1'000'000'000 / 30;

  // Whether a frame at now_ns is painted; if so, it counts as painted.
  bool due(std::int64_t now_ns) {
    if (painted_ && now_ns - last_ns_ < kMinPeriodNs) return false;
    painted_ = true;
    last_ns_ = now_ns;
    return true;
  }

 private:
  bool painted_ = false;
  std::int64_t last_ns_ = 0;
};

}  // namespace ravon::apps
