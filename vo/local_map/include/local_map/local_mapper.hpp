#pragma once
// The local obstacle map, whole: dense stereo on the rectified pair, with the wrong-flow regions cut out,
// inserted into the occupancy map at the frame's fused pose, then projected onto the obstacle grid. One
// update per call; LocalMapper::due says when the next one is wanted (LocalMapParams::rate_hz).
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "local_map/dense_stereo.hpp"
#include "local_map/obstacle_grid.hpp"
#include "local_map/occupancy_map.hpp"
#include "local_map/params.hpp"

namespace ravon::local_map {

struct MapFrame {
  std::int64_t t_ns = 0;
  cv::Mat left, right;                                                  // rectified, Mono8, full resolution
  Eigen::Isometry3d odom_from_camera = Eigen::Isometry3d::Identity();   // the rectified left camera
  Eigen::Isometry3d odom_from_vehicle = Eigen::Isometry3d::Identity();  // its origin is on the ground
  std::span<const cv::Point2f> wrong_flow;  // the gate's wrong-flow tracks in the left image
};

struct MapTimes {
  double stereo_ms = 0, insert_ms = 0, project_ms = 0, total_ms = 0;
};

class LocalMapper {
 public:
  // The params must pass validate().
  LocalMapper(const LocalMapParams& params, const RectifiedStereo& camera);

  bool due(std::int64_t t_ns) const;
  void update(const MapFrame& frame);

  const ObstacleGrid& grid() const { return grid_; }
  const OccupancyMap& map() const { return map_; }
  const MapTimes& times() const { return times_; }
  std::size_t points() const { return points_.size(); }  // the last update's, after masking
  std::uint64_t updates() const { return updates_; }

 private:
  LocalMapParams params_;
  DenseStereo stereo_;
  OccupancyMap map_;
  GridProjector projector_;
  ObstacleGrid grid_;
  MapTimes times_;
  cv::Mat exclude_;
  std::vector<Eigen::Vector3f> points_;
  std::int64_t last_t_ns_ = 0;
  std::uint64_t updates_ = 0;
};

}  // namespace ravon::local_map
