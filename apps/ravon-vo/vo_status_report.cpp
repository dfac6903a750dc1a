#include "vo_status_report.hpp"

namespace ravon::apps {

using drivers::dds::VoHealth;

drivers::dds::VoStatus vo_status_of(const PoseRecord& record) {
  drivers::dds::VoStatus status;
  status.stamp = hal::SystemTime{record.t_ns};
  status.tracked = static_cast<std::uint32_t>(record.report.tracked);
  status.wrong_flow = static_cast<std::uint32_t>(record.wrong_flow);
  status.inliers = static_cast<std::uint32_t>(record.report.inliers);
  status.vision_only = record.odometry.vision_only();
  status.prior_distrusted = record.report.prior_distrusted;
  status.camera_lost = record.camera_lost;
  status.receive_to_pose_ns = record.ingest_to_pose_ns;
  if (record.camera_lost || !record.vo_ok) {
    status.health = status.vision_only ? VoHealth::kLost : VoHealth::kOdometryFallback;
  } else if (record.report.prior_distrusted || record.report.filter_overruled) {
    status.health = VoHealth::kDegraded;
  } else {
    status.health = VoHealth::kOk;
  }
  return status;
}

bool StatusSchedule::due(const drivers::dds::VoStatus& status) {
  const bool is_due = !last_ || status.health != last_->health || status.vision_only != last_->vision_only ||
                      status.prior_distrusted != last_->prior_distrusted ||
                      status.camera_lost != last_->camera_lost ||
                      status.stamp.ns - last_->stamp.ns >= kPeriodNs;
  if (is_due) last_ = status;
  return is_due;
}

}  // namespace ravon::apps
