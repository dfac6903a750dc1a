#pragma once
// The live view's status line, from one pose record: what the VO is doing on this frame.
// First line: frame, rate, tracks kept and rejected, inliers, receive-to-pose latency.
// Second line: the estimator's state and the odometry's and the time's health.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "pipeline_run.hpp"

namespace ravon::apps {

struct StatusContext {
  double frames_per_second = 0;
  vo::Estimator estimator = vo::Estimator::kTwoFrame;
  std::string_view time_health;  // the NTP check's state; empty: no check configured
  bool paused = false;
};

std::array<std::string, 2> status_text(const PoseRecord& record, const StatusContext& context);

// Frames per second over the poses' arrival, smoothed over about ten frames.
class FrameRate {
 public:
  double add(std::int64_t now_ns);

 private:
  std::int64_t last_ns_ = 0;
  double mean_period_s_ = 0;
};

}  // namespace ravon::apps
