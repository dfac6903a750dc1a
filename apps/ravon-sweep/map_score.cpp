#include "map_score.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace ravon::sweep {
namespace {

constexpr double kNearPathM = 10;
constexpr double kMarginM = 30;  // the raster reaches this far beyond the driven path
constexpr std::int64_t kGhostAfterNs = 2'000'000'000;
constexpr int kSeenStride = 4;  // true depth pixels sampled for "the camera saw it"
constexpr std::uint8_t kStateFree = 1, kStateOccupied = 2;

}  // namespace

MapScore::MapScore(const mocks::sim::SimWorld& world, const Eigen::Isometry3d& world_from_odom,
                   const local_map::LocalMapParams& params)
    : world_(world),
      world_from_odom_(world_from_odom),
      odom_from_world_(world_from_odom.inverse()),
      range_m_(params.stereo.max_range_m),
      band_{params.grid.min_height_m, params.grid.max_height_m} {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const hal::StampedPose& pose : world.vehicle_trajectory()) {
    const Eigen::Vector3d p =
        odom_from_world_ *
        Eigen::Vector3d(pose.pose.translation[0], pose.pose.translation[1], pose.pose.translation[2]);
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  const double cell = params.grid.cell_m;
  cells_ = {std::floor((x0 - kMarginM) / cell) * cell, std::floor((y0 - kMarginM) / cell) * cell, cell,
            static_cast<int>(std::ceil((x1 - x0 + 2 * kMarginM) / cell)),
            static_cast<int>(std::ceil((y1 - y0 + 2 * kMarginM) / cell))};
  truth_ = mocks::sim::true_obstacle_grid(world, cells_, world_from_odom_, band_);
  seen_ = cv::Mat::zeros(cells_.rows, cells_.cols, CV_8UC1);
  path_ = cv::Mat::zeros(cells_.rows, cells_.cols, CV_8UC1);
  state_ = cv::Mat::zeros(cells_.rows, cells_.cols, CV_8UC1);
  const auto count = static_cast<std::size_t>(cells_.rows) * cells_.cols;
  last_covered_ns_.assign(count, -1);
  is_pending_.assign(count, 0);
}

void MapScore::observe(const mocks::sim::GroundTruthFrame& truth) {
  const auto mark = [&](cv::Mat& raster, const Eigen::Vector3d& odom) {
    const int col = static_cast<int>(std::floor((odom.x() - cells_.origin_x) / cells_.cell_m));
    const int row = static_cast<int>(std::floor((odom.y() - cells_.origin_y) / cells_.cell_m));
    if (col >= 0 && row >= 0 && col < cells_.cols && row < cells_.rows)
      raster.at<std::uint8_t>(row, col) = 255;
  };
  mark(path_, odom_from_world_ * truth.world_from_vehicle.translation());

  const hal::CameraIntrinsics& k = world_.calibration().left;
  const Eigen::Isometry3d odom_from_left = odom_from_world_ * truth.world_from_left;
  std::array<bool, 256> in_view{};
  for (int v = 0; v < truth.depth_m.rows; v += 1) {
    const auto* ids = truth.object_id.ptr<std::uint8_t>(v);
    const auto* depth = truth.depth_m.ptr<float>(v);
    for (int u = 0; u < truth.depth_m.cols; ++u) {
      in_view[ids[u]] = true;
      if (v % kSeenStride != 0 || u % kSeenStride != 0 || ids[u] != 0) continue;
      const auto z = static_cast<double>(depth[u]);
      if (!std::isfinite(z) || z > range_m_) continue;
      mark(seen_, odom_from_left * Eigen::Vector3d((u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z));
    }
  }

  mocks::sim::disturber_cells(world_, truth, cells_, world_from_odom_, band_, covered_);
  for (const mocks::sim::DisturberCells& disturber : covered_) {
    if (!in_view[disturber.id]) continue;
    for (const cv::Point& c : disturber.cells) {
      if (truth_.at<std::uint8_t>(c.y, c.x)) continue;
      const std::size_t i = index(c.x, c.y);
      last_covered_ns_[i] = truth.true_ns;
      if (!is_pending_[i]) {
        is_pending_[i] = 1;
        pending_.push_back(i);
      }
    }
  }
}

void MapScore::on_map(const local_map::ObstacleGrid& grid, std::int64_t t_ns, double update_ms) {
  ++result_.updates;
  update_ms_.push_back(update_ms);
  // The map's cells on the raster: both are whole cells of the same size in odom.
  const int dc = static_cast<int>(std::lround((grid.origin_x - cells_.origin_x) / cells_.cell_m));
  const int dr = static_cast<int>(std::lround((grid.origin_y - cells_.origin_y) / cells_.cell_m));
  for (int r = 0; r < grid.rows; ++r) {
    const int row = r + dr;
    if (row < 0 || row >= cells_.rows) continue;
    auto* state = state_.ptr<std::uint8_t>(row);
    for (int c = 0; c < grid.cols; ++c) {
      const int col = c + dc;
      if (col < 0 || col >= cells_.cols) continue;
      const std::int8_t s = grid.at(c, r);
      if (s == local_map::kOccupied)
        state[col] = kStateOccupied;
      else if (s == local_map::kFree)
        state[col] = kStateFree;
    }
  }
  for (std::size_t p = 0; p < pending_.size();) {
    const std::size_t i = pending_[p];
    if (t_ns - last_covered_ns_[i] < kGhostAfterNs) {
      ++p;
      continue;
    }
    const int col = static_cast<int>(i % static_cast<std::size_t>(cells_.cols)) - dc;
    const int row = static_cast<int>(i / static_cast<std::size_t>(cells_.cols)) - dr;
    if (col >= 0 && row >= 0 && col < grid.cols && row < grid.rows) {
      ++result_.ghost_checks;
      if (grid.at(col, row) == local_map::kOccupied) ++result_.ghosts;
    }
    is_pending_[i] = 0;
    pending_[p] = pending_.back();
    pending_.pop_back();
  }
}

MapCellResult MapScore::finish() {
  cv::Mat not_path, distance;
  cv::bitwise_not(path_, not_path);
  cv::distanceTransform(not_path, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat predicted = state_ == kStateOccupied;
  cv::Mat truth_grown, predicted_grown;
  const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::dilate(truth_, truth_grown, square);
  cv::dilate(predicted, predicted_grown, square);
  const double near_cells = kNearPathM / cells_.cell_m;
  scored_ = cv::Mat::zeros(cells_.rows, cells_.cols, CV_8UC1);
  for (int row = 0; row < cells_.rows; ++row) {
    for (int col = 0; col < cells_.cols; ++col) {
      if (!seen_.at<std::uint8_t>(row, col) || static_cast<double>(distance.at<float>(row, col)) > near_cells)
        continue;
      scored_.at<std::uint8_t>(row, col) = 255;
      ++result_.scored_cells;
      const bool t = truth_.at<std::uint8_t>(row, col) != 0;
      const bool p = predicted.at<std::uint8_t>(row, col) != 0;
      result_.true_obstacles += t;
      result_.predicted_obstacles += p;
      result_.hits += t && p;
      result_.predicted_near_true += p && truth_grown.at<std::uint8_t>(row, col);
      result_.true_near_predicted += t && predicted_grown.at<std::uint8_t>(row, col);
    }
  }
  if (!update_ms_.empty()) {
    auto mid = update_ms_.begin() + static_cast<std::ptrdiff_t>(update_ms_.size() / 2);
    std::nth_element(update_ms_.begin(), mid, update_ms_.end());
    result_.median_update_ms = *mid;
  }
  return result_;
}

cv::Mat MapScore::comparison() const {
  cv::Mat picture(cells_.rows, cells_.cols, CV_8UC3);
  for (int row = 0; row < cells_.rows; ++row) {
    auto* out = picture.ptr<cv::Vec3b>(cells_.rows - 1 - row);
    for (int col = 0; col < cells_.cols; ++col) {
      const bool t = truth_.at<std::uint8_t>(row, col) != 0;
      const std::uint8_t s = state_.at<std::uint8_t>(row, col);
      const bool p = s == kStateOccupied;
      cv::Vec3b colour = s == kStateFree ? cv::Vec3b(255, 255, 255) : cv::Vec3b(170, 170, 170);
      if (t && p)
        colour = {0, 170, 0};
      else if (p)
        colour = {0, 0, 230};
      else if (t)
        colour = {230, 80, 0};
      if (!scored_.at<std::uint8_t>(row, col)) colour /= 3;
      if (path_.at<std::uint8_t>(row, col)) colour = {0, 0, 0};
      out[col] = colour;
    }
  }
  return picture;
}

}  // namespace ravon::sweep
