#include "vo_publication.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

namespace ravon::apps {

void VoPublication::count(const hal::Status& written, const char* what) {
  if (written) return;
  if (report_.failed_writes == 0) spdlog::warn("DDS: {} not published: {}", what, written.error().message);
  ++report_.failed_writes;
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
  const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::steady_clock::now().time_since_epoch())
                               .count();
  receive_to_published_.add(now - record.ingest_ns);
  pose_to_published_.add(now - record.ingest_ns - record.ingest_to_pose_ns);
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
         std::to_string(report.statuses) + " statuses, " + std::to_string(report.failed_writes) +
         " failed writes; latency receive -> published: " + pipeline::format(report.receive_to_published) +
         ", pose -> published: " + pipeline::format(report.pose_to_published);
}

}  // namespace ravon::apps
