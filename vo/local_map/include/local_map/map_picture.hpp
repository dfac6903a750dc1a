#pragma once
// A top view of the obstacle grid: occupied cells black, free ones white, unknown grey, with the driven path
// and the camera's field of view. North (odom +y) is up, +x to the right.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <span>

#include "local_map/obstacle_grid.hpp"

namespace ravon::local_map {

struct PictureView {
  Eigen::Isometry3d odom_from_camera = Eigen::Isometry3d::Identity();  // x right, y down, z forward
  double half_fov_rad = 0;                                             // horizontal; 0 draws no field of view
  double range_m = 0;
  int pixels_per_cell = 2;
};

void draw_map_picture(const ObstacleGrid& grid, std::span<const Eigen::Vector2d> path,
                      const PictureView& view, cv::Mat& out);

}  // namespace ravon::local_map
