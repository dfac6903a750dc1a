#include "local_map/occupancy_map.hpp"

#include <cmath>

#include "croppable_octree.hpp"

namespace ravon::local_map {

OccupancyMap::OccupancyMap(const OccupancyParams& params)
    : params_(params),
      obstacle_log_odds_(octomap::logodds(params.occupied_probability)),
      tree_(std::make_unique<CroppableOcTree>(params.resolution_m)) {
  tree_->setProbHit(params.hit_probability);
  tree_->setProbMiss(params.miss_probability);
  tree_->setClampingThresMin(params.clamp_min);
  tree_->setClampingThresMax(params.clamp_max);
}

OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

const octomap::OcTree& OccupancyMap::tree() const {
  return *tree_;
}

void OccupancyMap::insert(const std::vector<Eigen::Vector3f>& points_camera,
                          const Eigen::Isometry3d& odom_from_camera, double max_range_m) {
  const Eigen::Isometry3f pose = odom_from_camera.cast<float>();
  const Eigen::Vector3f origin = pose.translation();
  const float half_height = static_cast<float>(params_.height_window_m);
  // Points beyond the range only clear up to it. Moved onto a sphere just past it, they fall into few voxels,
  // and the discretised update casts one ray per voxel instead of one per far point.
  const auto beyond = static_cast<float>(max_range_m + params_.resolution_m);
  cloud_.clear();
  cloud_.reserve(points_camera.size());
  for (const Eigen::Vector3f& p : points_camera) {
    Eigen::Vector3f q = pose * p;
    const float distance = (q - origin).norm();
    if (distance > beyond) q = origin + (q - origin) * (beyond / distance);
    if (std::abs(q.z() - origin.z()) > half_height) continue;
    cloud_.push_back(q.x(), q.y(), q.z());
  }
  // Discretised: one ray per end voxel, not per point; the update is the same at this resolution.
  tree_->insertPointCloud(cloud_, octomap::point3d(origin.x(), origin.y(), origin.z()), max_range_m, true,
                          true);
}

void OccupancyMap::keep_around(const Eigen::Vector3d& vehicle) {
  if (pruned_ && (vehicle - last_pruned_at_).head<2>().norm() < params_.prune_every_m) return;
  pruned_ = true;
  last_pruned_at_ = vehicle;
  const auto half = static_cast<float>(params_.extent_m / 2);
  const auto height = static_cast<float>(params_.height_window_m);
  const Eigen::Vector3f v = vehicle.cast<float>();
  tree_->crop(octomap::point3d(v.x() - half, v.y() - half, v.z() - height),
              octomap::point3d(v.x() + half, v.y() + half, v.z() + height));
}

}  // namespace ravon::local_map
