#pragma once
// The probabilistic 3D occupancy map (OctoMap): stereo points go in at the fused pose of their frame, and ray
// casting clears the free space between the camera and each point, so that what moved away clears. It keeps
// only a box around the vehicle (OccupancyParams::extent_m and height_window_m), so its memory is bounded.
// Frame: odom (z up).
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <vector>

#include "local_map/params.hpp"

namespace ravon::local_map {

class CroppableOcTree;

class OccupancyMap {
 public:
  explicit OccupancyMap(const OccupancyParams& params);
  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;

  // Points in the camera frame; `max_range_m` bounds the rays (longer points clear up to it).
  void insert(const std::vector<Eigen::Vector3f>& points_camera, const Eigen::Isometry3d& odom_from_camera,
              double max_range_m);
  // Forgets what lies outside the box around `vehicle` once the vehicle has moved prune_every_m since the
  // last time.
  void keep_around(const Eigen::Vector3d& vehicle);

  const octomap::OcTree& tree() const;
  // A leaf is an obstacle from this log-odds on (OccupancyParams::occupied_probability), free below 0.
  float obstacle_log_odds() const { return obstacle_log_odds_; }
  std::size_t memory_bytes() const { return tree().memoryUsage(); }
  std::size_t leaves() const { return tree().getNumLeafNodes(); }

 private:
  OccupancyParams params_;
  float obstacle_log_odds_;
  std::unique_ptr<CroppableOcTree> tree_;
  octomap::Pointcloud cloud_;
  Eigen::Vector3d last_pruned_at_;
  bool pruned_ = false;
};

}  // namespace ravon::local_map
