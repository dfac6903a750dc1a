#pragma once
// The project's status values <-> ravon_msgs VoStatus and TimeHealth.
#include <cstdint>
#include <string>

#include "drivers/dds/message_types.hpp"
#include "hal/result.hpp"
#include "hal/time.hpp"

namespace ravon::drivers::dds {

enum class VoHealth : std::uint8_t {
  kOk = ravon_msgs_msg_dds__VoStatus_Constants_HEALTH_OK,
  kDegraded = ravon_msgs_msg_dds__VoStatus_Constants_HEALTH_DEGRADED,
  kOdometryFallback = ravon_msgs_msg_dds__VoStatus_Constants_HEALTH_ODOMETRY_FALLBACK,
  kLost = ravon_msgs_msg_dds__VoStatus_Constants_HEALTH_LOST,
};

struct VoStatus {
  hal::SystemTime stamp;  // the image time of the frame
  std::uint32_t tracked = 0;
  std::uint32_t wrong_flow = 0;
  std::uint32_t inliers = 0;
  VoHealth health = VoHealth::kOk;
  bool vision_only = false;
  bool prior_distrusted = false;
  bool camera_lost = false;
  std::int64_t receive_to_pose_ns = 0;
};

struct TimeHealth {
  hal::SystemTime stamp;
  std::string clock;
  bool ready = false;
  std::int64_t error_bound_ns = 0;
  std::uint32_t epoch = 0;
  std::uint64_t samples = 0;
  std::uint64_t outliers = 0;
  std::uint64_t resets = 0;
  std::uint64_t clock_steps = 0;
};

// `frame` becomes header.frame_id and must outlive `out`'s use, like `status.clock` for TimeHealth.
void to_ros_vo_status(const VoStatus& status, const std::string& frame, VoStatusMsg& out);
// kInvalidData for a health value outside VoStatus_Constants or counts that do not add up.
hal::Result<VoStatus> vo_status_from_ros(const VoStatusMsg& message);

void to_ros_time_health(const TimeHealth& health, TimeHealthMsg& out);
hal::Result<TimeHealth> time_health_from_ros(const TimeHealthMsg& message);

}  // namespace ravon::drivers::dds
