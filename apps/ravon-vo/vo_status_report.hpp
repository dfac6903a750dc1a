#pragma once
// /vo/status from the poses: each frame's state, and when it is due. It goes out on the first frame, on
// every change of health, vision_only, prior_distrusted or camera_lost, and otherwise once a second of
// image time (so a replay at any speed sends as a live run did).
// Health: kLost where neither vision nor odometry gave this frame's motion (no images or a failed step,
// and no prior); kOdometryFallback where the odometry carried it; kDegraded where vision did, but the track
// filter distrusted the prior or overruled the vision estimate; kOk otherwise.
#include <cstdint>
#include <optional>

#include "drivers/dds/status_conversion.hpp"
#include "pipeline_run.hpp"

namespace ravon::apps {

drivers::dds::VoStatus vo_status_of(const PoseRecord& record);

class StatusSchedule {
 public:
  static constexpr std::int64_t kPeriodNs = 1'000'000'000;
  // Whether `status` is due; if so, it counts as sent.
  bool due(const drivers::dds::VoStatus& status);

 private:
  std::optional<drivers::dds::VoStatus> last_;
};

}  // namespace ravon::apps
