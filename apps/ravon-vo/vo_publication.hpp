#pragma once
// The output stage's DDS side: a PoseSink that publishes each pose (/vo/odom and /tf) and the status when
// due (/vo/status), then hands the record on to the next sink (the files and the console). It runs on the
// pipeline's output thread, so the VO never waits on it; each write blocks at most
// drivers::dds::kMaxBlockingTime, and a failed write is counted (the first logged), not retried.
#include <cstddef>
#include <string>

#include "drivers/dds/vo_publisher.hpp"
#include "pipeline/latency_stats.hpp"
#include "pipeline_run.hpp"
#include "published_odometry.hpp"
#include "vo_status_report.hpp"

namespace ravon::apps {

struct PublicationReport {
  std::size_t poses = 0;  // published on /vo/odom and /tf
  std::size_t statuses = 0;
  std::size_t failed_writes = 0;
  pipeline::LatencySummary receive_to_published;  // the driver's receive to the return of the writes
  pipeline::LatencySummary pose_to_published;     // the output stage's own share of it
};

class VoPublication final : public PoseSink {
 public:
  VoPublication(drivers::dds::VoPublisher publisher, PoseSink& next)
      : publisher_(std::move(publisher)), next_(next) {}

  void on_pose(const PoseRecord& record) override;
  PublicationReport report() const;

 private:
  void count(const hal::Status& written, const char* what);

  drivers::dds::VoPublisher publisher_;
  PoseSink& next_;
  PublishedOdometry odometry_;
  StatusSchedule schedule_;
  PublicationReport report_;
  pipeline::LatencyStats receive_to_published_, pose_to_published_;
};

// "published 123 poses ..., latency receive -> published: p50 ...".
std::string format(const PublicationReport& report);

}  // namespace ravon::apps
