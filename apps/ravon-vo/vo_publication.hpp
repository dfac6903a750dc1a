#pragma once
// The output stage's DDS side: a PoseSink that publishes each pose (/vo/odom and /tf), the status when
// due (/vo/status) and, once a second of image time, the mappings of the device clocks that stamp the run
// (/time_health: "camera", and "dsp" and "ptu" where their feeds are local), then hands the record on to the
// next sink (the files and the console). It runs on the pipeline's output thread, so the VO never waits on
// it; each write blocks at most drivers::dds::kMaxBlockingTime, and a failed write is counted (the first
// logged), not retried.
#include <cstddef>
#include <cstdint>
#include <optional>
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
  std::size_t clock_healths = 0;  // one per clock and second
  std::size_t failed_writes = 0;
  pipeline::LatencySummary receive_to_published;  // the driver's receive to the return of the writes
  pipeline::LatencySummary pose_to_published;     // the output stage's own share of it
};

// The feeds whose clocks go out beside the camera's (null: none). An odometry feed over DDS reports none: its
// node publishes its own.
struct PublishedClocks {
  const odometry_input::OdometryFeed* wheels = nullptr;
  const odometry_input::HeadFeed* head = nullptr;
};

class VoPublication final : public PoseSink {
 public:
  // Without `health`, no /time_health.
  VoPublication(drivers::dds::VoPublisher publisher, std::optional<drivers::dds::TimeHealthPublisher> health,
                PublishedClocks clocks, PoseSink& next)
      : publisher_(std::move(publisher)), health_(std::move(health)), clocks_(clocks), next_(next) {}

  void on_pose(const PoseRecord& record) override;
  PublicationReport report() const;

 private:
  void count(const hal::Status& written, const char* what);
  void publish_clocks(const PoseRecord& record);

  drivers::dds::VoPublisher publisher_;
  std::optional<drivers::dds::TimeHealthPublisher> health_;
  PublishedClocks clocks_;
  PoseSink& next_;
  std::optional<drivers::dds::TimeHealth> camera_clock_;  // the latest frame's
  std::optional<std::int64_t> clocks_sent_ns_;            // image time
  PublishedOdometry odometry_;
  StatusSchedule schedule_;
  PublicationReport report_;
  pipeline::LatencyStats receive_to_published_, pose_to_published_;
};

// "published 123 poses ..., latency receive -> published: p50 ...".
std::string format(const PublicationReport& report);

}  // namespace ravon::apps
