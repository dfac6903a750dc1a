#include "local_map/map_picture.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace ravon::local_map {
namespace {

const cv::Vec3b kOccupiedColour(0, 0, 0);
const cv::Vec3b kFreeColour(255, 255, 255);
const cv::Vec3b kUnknownColour(170, 170, 170);
const cv::Scalar kPathColour(0, 0, 230);
const cv::Scalar kFovColour(230, 140, 40);

}  // namespace

void draw_map_picture(const ObstacleGrid& grid, std::span<const Eigen::Vector2d> path,
                      const PictureView& view, cv::Mat& out) {
  const int k = view.pixels_per_cell;
  out.create(grid.rows * k, grid.cols * k, CV_8UC3);
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      const std::int8_t state = grid.at(col, row);
      const cv::Vec3b colour = state == kOccupied ? kOccupiedColour
                               : state == kFree   ? kFreeColour
                                                  : kUnknownColour;
      out(cv::Rect(col * k, (grid.rows - 1 - row) * k, k, k))
          .setTo(cv::Scalar(colour[0], colour[1], colour[2]));
    }
  }
  const auto pixel = [&](const Eigen::Vector2d& p) {
    return cv::Point(
        static_cast<int>(std::lround((p.x() - grid.origin_x) / grid.cell_m * k)),
        static_cast<int>(std::lround(grid.rows * k - (p.y() - grid.origin_y) / grid.cell_m * k)));
  };
  std::vector<cv::Point> line;
  line.reserve(path.size());
  for (const Eigen::Vector2d& p : path) line.push_back(pixel(p));
  if (line.size() > 1) cv::polylines(out, line, false, kPathColour, 2, cv::LINE_AA);
  if (view.half_fov_rad > 0 && view.range_m > 0) {
    // The optical axis, levelled onto the ground plane.
    const Eigen::Vector3d axis = view.odom_from_camera.linear().col(2);
    const double heading = std::atan2(axis.y(), axis.x());
    const Eigen::Vector2d apex = view.odom_from_camera.translation().head<2>();
    std::vector<cv::Point> wedge{pixel(apex)};
    for (double a : {heading - view.half_fov_rad, heading + view.half_fov_rad})
      wedge.push_back(pixel(apex + view.range_m * Eigen::Vector2d(std::cos(a), std::sin(a))));
    cv::polylines(out, wedge, true, kFovColour, 2, cv::LINE_AA);
  }
}

}  // namespace ravon::local_map
