#include "local_map/obstacle_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ravon::local_map {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct CellRange {
  int c0, c1, r0, r1;  // inclusive
};

}  // namespace

bool ObstacleGrid::cell_of(double x, double y, int& col, int& row) const {
  col = static_cast<int>(std::floor((x - origin_x) / cell_m));
  row = static_cast<int>(std::floor((y - origin_y) / cell_m));
  return col >= 0 && row >= 0 && col < cols && row < rows;
}

void GridProjector::project(const OccupancyMap& map, const Eigen::Vector3d& vehicle, ObstacleGrid& out) {
  const double cell = params_.cell_m;
  const int n = static_cast<int>(std::lround(params_.extent_m / cell));
  out.cell_m = cell;
  out.cols = out.rows = n;
  out.origin_x = std::floor((vehicle.x() - params_.extent_m / 2) / cell) * cell;
  out.origin_y = std::floor((vehicle.y() - params_.extent_m / 2) / cell) * cell;
  const auto count = static_cast<std::size_t>(n) * n;
  lowest_.assign(count, kNoHeight);
  free_low_.assign(count, kInf);
  free_high_.assign(count, -kInf);
  occupied_.clear();

  // A leaf covers the cells under its cube; a pruned leaf is bigger than one voxel.
  const auto cells_under = [&](const Leaf& leaf) {
    const double half = leaf.size / 2;
    const double inset = 0.25 * map.tree().getResolution();
    const auto index = [&](double v, double origin) {
      return static_cast<int>(std::floor((v - origin) / cell));
    };
    return CellRange{std::max(0, index(leaf.x - half + inset, out.origin_x)),
                     std::min(n - 1, index(leaf.x + half - inset, out.origin_x)),
                     std::max(0, index(leaf.y - half + inset, out.origin_y)),
                     std::min(n - 1, index(leaf.y + half - inset, out.origin_y))};
  };

  const octomap::OcTree& tree = map.tree();
  const double resolution = tree.getResolution();
  const double depth = 4 * params_.max_height_m + 2;
  const octomap::point3d low(static_cast<float>(out.origin_x), static_cast<float>(out.origin_y),
                             static_cast<float>(vehicle.z() - depth));
  const octomap::point3d high(static_cast<float>(out.origin_x + n * cell),
                              static_cast<float>(out.origin_y + n * cell),
                              static_cast<float>(vehicle.z() + depth));
  for (auto it = tree.begin_leafs_bbx(low, high), end = tree.end_leafs_bbx(); it != end; ++it) {
    const Leaf leaf{it.getX(), it.getY(), it.getZ(), it.getSize()};
    const CellRange range = cells_under(leaf);
    if (range.c0 > range.c1 || range.r0 > range.r1) continue;
    const float bottom = static_cast<float>(leaf.z - leaf.size / 2 + resolution / 2);
    const float top = static_cast<float>(leaf.z + leaf.size / 2 - resolution / 2);
    const float log_odds = it->getLogOdds();
    const bool occupied = log_odds >= map.obstacle_log_odds();
    if (!occupied && log_odds >= 0) continue;  // seen occupied, not yet confirmed
    if (occupied) occupied_.push_back(leaf);
    for (int r = range.r0; r <= range.r1; ++r)
      for (int col = range.c0; col <= range.c1; ++col) {
        const std::size_t i = static_cast<std::size_t>(r) * n + col;
        if (occupied) {
          if (std::isnan(lowest_[i]) || bottom < lowest_[i]) lowest_[i] = bottom;
        } else {
          free_low_[i] = std::min(free_low_[i], bottom);
          free_high_[i] = std::max(free_high_[i], top);
        }
      }
  }

  ground_.estimate(lowest_, n, n, params_);
  out.ground.resize(count);
  for (int r = 0; r < n; ++r)
    for (int col = 0; col < n; ++col)
      out.ground[static_cast<std::size_t>(r) * n + col] = ground_.height(col, r);
  // Where the map saw no ground near a cell, the vehicle's own ground stands in for it.
  const auto ground_at = [&](std::size_t i) {
    return std::isnan(out.ground[i]) ? static_cast<float>(vehicle.z()) : out.ground[i];
  };

  out.cells.assign(count, kUnknown);
  const auto min_h = static_cast<float>(params_.min_height_m);
  const auto max_h = static_cast<float>(params_.max_height_m);
  for (const Leaf& leaf : occupied_) {
    const CellRange range = cells_under(leaf);
    const float bottom = static_cast<float>(leaf.z - leaf.size / 2 + resolution / 2);
    const float top = static_cast<float>(leaf.z + leaf.size / 2 - resolution / 2);
    for (int r = range.r0; r <= range.r1; ++r)
      for (int col = range.c0; col <= range.c1; ++col) {
        const std::size_t i = static_cast<std::size_t>(r) * n + col;
        const float g = ground_at(i);
        if (top - g >= min_h && bottom - g <= max_h) out.cells[i] = kOccupied;
      }
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (out.cells[i] == kOccupied) continue;
    const float g = ground_at(i);
    const bool ground_seen = !std::isnan(lowest_[i]) && lowest_[i] - g < min_h;
    const bool air_seen = free_high_[i] - g >= min_h && free_low_[i] - g <= max_h;
    if (ground_seen || air_seen) out.cells[i] = kFree;
  }
}

}  // namespace ravon::local_map
