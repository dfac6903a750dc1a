#include "vo_publication.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "timesync/system_clock.hpp"

namespace ravon::apps {

void VoPublication::count(const hal::Status& written, const char* what) {
  if (written) return;
  if (report_.failed_writes == 0) spdlog::warn("DDS: {} not published: {}", what, written.error().message);
  ++report_.failed_writes;
}

void VoPublication::publish_clocks(const PoseRecord& record) {
  if (record.camera_clock) camera_clock_ = record.camera_clock;
  if (!health_) return;
  if (clocks_sent_ns_ && record.t_ns - *clocks_sent_ns_ < StatusSchedule::kPeriodNs) return;
  clocks_sent_ns_ = record.t_ns;
  const hal::SystemTime now = timesync::system_now();
  std::optional<drivers::dds::TimeHealth> camera = camera_clock_;
  if (camera) camera->stamp = now;
  for (const auto& clock : {camera, clocks_.wheels ? clocks_.wheels->time_health(now) : std::nullopt,
                            clocks_.head ? clocks_.head->time_health(now) : std::nullopt}) {
    if (!clock) continue;
    const hal::Status written = health_->publish(*clock);
    count(written, "a clock's health");
    if (written) ++report_.clock_healths;
  }
}

void VoPublication::on_pose(const PoseRecord& record) {
  const hal::Status pose_written = publisher_.publish(odometry_.next(record));
  count(pose_written, "a pose");
  if (pose_written) ++report_.poses;
  if (const drivers::dds::VoStatus status = vo_status_of(record); schedule_.due(status)) {
    const hal::Status status_written = publisher_.publish(status);
    count(status_written, "a status");
    if (status_written) ++report_.statuses;
  }
  publish_clocks(record);
  const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::steady_clock::now().time_since_epoch())
                               .count();
  if (!record.waited_for_clock) {
    receive_to_published_.add(now - record.ingest_ns);
    pose_to_published_.add(now - record.ingest_ns - record.ingest_to_pose_ns);
  }
  next_.on_pose(record);
}

PublicationReport VoPublication::report() const {
  PublicationReport out = report_;
  out.receive_to_published = receive_to_published_.summary();
  out.pose_to_published = pose_to_published_.summary();
  return out;
}

std::string format(const PublicationReport& report) {
  return "DDS: published " + std::to_string(report.poses) + " poses (odometry and transform), " +
         std::to_string(report.statuses) + " statuses, " + std::to_string(report.clock_healths) +
         " clock healths, " + std::to_string(report.failed_writes) +
         " failed writes; latency receive -> published: " + pipeline::format(report.receive_to_published) +
         ", pose -> published: " + pipeline::format(report.pose_to_published);
}

}  // namespace ravon::apps
