#include "map_stage.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "local_map/map_picture.hpp"

namespace ravon::apps {
namespace {

local_map::RectifiedStereo rectified_stereo(const vo::StereoGeometry& g) {
  return {g.fx, g.fy, g.cx, g.cy, g.baseline, g.disparity_shift};
}

// The map's heights need a z-up odom frame. A source without camera-vehicle extrinsics (KITTI) gives the
// identity: the camera is then taken as level and looking forward (camera x right, y down, z forward).
Eigen::Isometry3d map_vehicle_from_camera(const Eigen::Isometry3d& extrinsics) {
  if (!extrinsics.isApprox(Eigen::Isometry3d::Identity())) return extrinsics;
  spdlog::warn(
      "map: the source gives no camera-vehicle extrinsics; the map takes the camera as level and "
      "looking forward");
  Eigen::Isometry3d level = Eigen::Isometry3d::Identity();
  level.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return level;
}

}  // namespace

hal::Result<std::unique_ptr<MapStage>> MapStage::open(
    const MapStageOptions& options, const vo::StereoGeometry& geometry,
    std::optional<drivers::dds::OccupancyGridPublisher> publisher) {
  if (const hal::Status valid = local_map::validate(options.params); !valid)
    return tl::unexpected(valid.error());
  if (!(options.png_every_s >= 0))
    return hal::make_error(hal::ErrorCode::kConfig, "--map-png-every: must be >= 0 s");
  auto log = MapLog::open(options.folder / "map.csv");
  if (!log) return tl::unexpected(log.error());
  return std::unique_ptr<MapStage>(new MapStage(options, geometry, std::move(*log), std::move(publisher)));
}

MapStage::MapStage(const MapStageOptions& options, const vo::StereoGeometry& geometry, MapLog log,
                   std::optional<drivers::dds::OccupancyGridPublisher> publisher)
    : options_(options),
      half_fov_rad_(geometry.fx > 0 && geometry.width > 0 ? std::atan(0.5 * geometry.width / geometry.fx)
                                                          : 0),
      mailbox_(options.lossless),
      mapper_(options.params, rectified_stereo(geometry)),
      log_(std::move(log)),
      publisher_(std::move(publisher)) {
  message_.frame_id = options_.frame_id;
  thread_ = std::jthread([this] { run(); });
}

MapStage::~MapStage() {
  mailbox_.close();
}

void MapStage::on_step(const vo::StereoOdometry& odometry, const PoseRecord& record) {
  // The VO's own clock of what it sent, so that the mapper is only ever touched by the map's thread.
  if (last_posted_ns_ && static_cast<double>(record.t_ns - *last_posted_ns_) < 1e9 / options_.params.rate_hz)
    return;
  last_posted_ns_ = record.t_ns;
  mailbox_.post([&](MapRequest& slot) {
    slot.index = record.index;
    slot.t_ns = record.t_ns;
    odometry.rectified_left().copyTo(slot.left);
    odometry.rectified_right().copyTo(slot.right);
    if (record.head) {
      // A moving head: the frame's own extrinsics, as in the vehicle pose.
      slot.odom_from_vehicle = record.vehicle_pose;
      slot.odom_from_camera = record.vehicle_pose * odometry.vehicle_from_camera();
    } else {
      if (!vehicle_from_camera_)
        vehicle_from_camera_ = map_vehicle_from_camera(odometry.vehicle_from_camera());
      slot.odom_from_camera = *vehicle_from_camera_ * record.camera_pose;
      slot.odom_from_vehicle = slot.odom_from_camera * vehicle_from_camera_->inverse();
    }
    slot.wrong_flow.clear();
    for (const vo::TrackReport& track : odometry.report().tracks) {
      if (track.classification == vo::TrackClass::kWrongFlow) slot.wrong_flow.push_back(track.current);
    }
  });
}

void MapStage::run() {
  MapRequest request;
  while (mailbox_.take(request)) update(request);
}

void MapStage::update(const MapRequest& request) {
  mapper_.update({request.t_ns, request.left, request.right, request.odom_from_camera,
                  request.odom_from_vehicle, request.wrong_flow});
  totals_.add(static_cast<std::int64_t>(mapper_.times().total_ms * 1e6));
  log_.write(request.index, request.t_ns, mapper_);
  path_.push_back(request.odom_from_vehicle.translation().head<2>());
  last_camera_ = request.odom_from_camera;
  if (publisher_) publish(request.t_ns);
  if (options_.png_every_s > 0 &&
      (!last_picture_ns_ ||
       static_cast<double>(request.t_ns - *last_picture_ns_) >= options_.png_every_s * 1e9)) {
    last_picture_ns_ = request.t_ns;
    char name[32];
    std::snprintf(name, sizeof name, "map_%06llu.png", static_cast<unsigned long long>(request.index));
    write_picture(options_.folder / name);
  }
}

void MapStage::publish(std::int64_t t_ns) {
  const local_map::ObstacleGrid& grid = mapper_.grid();
  message_.stamp_ns = t_ns;
  message_.resolution_m = static_cast<float>(grid.cell_m);
  message_.width = static_cast<std::uint32_t>(grid.cols);
  message_.height = static_cast<std::uint32_t>(grid.rows);
  message_.origin_x = grid.origin_x;
  message_.origin_y = grid.origin_y;
  message_.cells.assign(grid.cells.begin(), grid.cells.end());
  if (const hal::Status written = publisher_->publish(message_); written) {
    ++report_.published;
  } else {
    if (report_.failed_publishes == 0)
      spdlog::warn("DDS: the local map not published: {}", written.error().message);
    ++report_.failed_publishes;
  }
}

void MapStage::write_picture(const std::filesystem::path& file) {
  const local_map::PictureView view{last_camera_, half_fov_rad_, options_.params.stereo.max_range_m, 2};
  local_map::draw_map_picture(mapper_.grid(), path_, view, picture_);
  if (!cv::imwrite(file.string(), picture_) && !report_.write_failed) {
    spdlog::error("{}: cannot write", file.string());
    report_.write_failed = true;
  }
}

MapReport MapStage::finish() {
  mailbox_.close();
  if (thread_.joinable()) thread_.join();
  if (mapper_.updates() > 0) write_picture(options_.folder / "map_final.png");
  if (!log_.close()) {
    spdlog::error("{}: write failed", (options_.folder / "map.csv").string());
    report_.write_failed = true;
  }
  report_.updates = mapper_.updates();
  report_.replaced = mailbox_.replaced();
  report_.median_total_ms = totals_.percentile_ms(50);
  report_.memory_bytes = mapper_.map().memory_bytes();
  return report_;
}

std::string format(const MapReport& report) {
  char line[256];
  std::snprintf(
      line, sizeof line,
      "map: %llu updates, median update %.1f ms, %llu frames replaced before mapped, memory %.2f MiB",
      static_cast<unsigned long long>(report.updates), report.median_total_ms,
      static_cast<unsigned long long>(report.replaced),
      static_cast<double>(report.memory_bytes) / (1024.0 * 1024.0));
  std::string text = line;
  if (report.published > 0 || report.failed_publishes > 0) {
    text += ", published " + std::to_string(report.published) + " grids (" +
            std::to_string(report.failed_publishes) + " failed)";
  }
  return text;
}

}  // namespace ravon::apps
