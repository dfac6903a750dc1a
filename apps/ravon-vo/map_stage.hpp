#pragma once
// The local obstacle map beside the VO (ravon-vo --map): on the VO's thread only a due check and a copy
// into the mailbox (map_mailbox.hpp); on the map's own thread the update (vo/local_map), map.csv, the grid
// on /local_map when publishing, and the top-view PNGs. Live, the VO never waits for the map: a frame the
// map thread had no time for is replaced by the next one and counted (MapStageOptions::lossless: it waits).
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "drivers/dds/occupancy_grid_publisher.hpp"
#include "local_map/local_mapper.hpp"
#include "map_log.hpp"
#include "map_mailbox.hpp"
#include "pipeline/latency_stats.hpp"
#include "pipeline_run.hpp"
#include "vo/stereo_geometry.hpp"

namespace ravon::apps {

struct MapStageOptions {
  local_map::LocalMapParams params;  // validated
  std::filesystem::path folder;      // map.csv and the PNGs
  double png_every_s = 0;            // map_<frame>.png this often (map time); 0: only map_final.png
  std::string frame_id = "odom";
  bool lossless = false;  // the VO waits for the map to take each frame (finite sources, see MapMailbox)
};

struct MapReport {
  std::uint64_t updates = 0;
  std::uint64_t replaced = 0;  // frames posted and replaced before the map thread took them
  double median_total_ms = 0;
  std::size_t memory_bytes = 0;  // the 3D map's, after the last update
  std::size_t published = 0, failed_publishes = 0;
  bool write_failed = false;
};

class MapStage final : public StereoTap {
 public:
  // `publisher`: absent, the grid is not published.
  static hal::Result<std::unique_ptr<MapStage>> open(
      const MapStageOptions& options, const vo::StereoGeometry& geometry,
      std::optional<drivers::dds::OccupancyGridPublisher> publisher);
  ~MapStage() override;

  // The VO's thread.
  void on_step(const vo::StereoOdometry& odometry, const PoseRecord& record) override;
  // Once, after the run: maps the last frame posted, then writes map_final.png and closes map.csv.
  MapReport finish();

 private:
  MapStage(const MapStageOptions& options, const vo::StereoGeometry& geometry, MapLog log,
           std::optional<drivers::dds::OccupancyGridPublisher> publisher);
  void run();
  void update(const MapRequest& request);
  void publish(std::int64_t t_ns);
  void write_picture(const std::filesystem::path& file);

  MapStageOptions options_;
  double half_fov_rad_;
  MapMailbox mailbox_;
  std::optional<std::int64_t> last_posted_ns_;            // the VO's thread
  std::optional<Eigen::Isometry3d> vehicle_from_camera_;  // the map's, from the first step
  // The map's thread from here on (finish() reads them after joining it).
  local_map::LocalMapper mapper_;
  MapLog log_;
  std::optional<drivers::dds::OccupancyGridPublisher> publisher_;
  drivers::dds::OccupancyGridMessage message_;
  std::vector<Eigen::Vector2d> path_;  // the vehicle at each update, for the pictures
  Eigen::Isometry3d last_camera_ = Eigen::Isometry3d::Identity();
  std::optional<std::int64_t> last_picture_ns_;
  cv::Mat picture_;
  pipeline::LatencyStats totals_;
  MapReport report_;
  std::jthread thread_;  // last: joined before the rest goes
};

// "map: 12 updates, median 85.3 ms, 3 frames replaced before mapped, memory 1.2 MiB, published 12".
std::string format(const MapReport& report);

}  // namespace ravon::apps
