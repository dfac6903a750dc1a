#pragma once
// True obstacle maps of the simulated world, for scoring a local obstacle map: which cells of a horizontal
// grid hold a surface of the static scenery, or of a disturber, within a height band above the terrain.
// Surfaces are sampled densely (at most a third of a cell apart along the triangle edges); a sample counts
// where its height above Terrain::height at its own (x, y) lies in the band. The terrain is no obstacle.
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "mocks/sim/world.hpp"

namespace ravon::mocks::sim {

// A horizontal grid of square cells in some frame G whose z is (roughly) up: cell (col, row) covers
// x in [origin_x + col * cell_m, + cell_m), y in [origin_y + row * cell_m, + cell_m).
struct CellGrid {
  double origin_x = 0, origin_y = 0, cell_m = 0.1;
  int cols = 0, rows = 0;
};

// Heights above the terrain, inclusive.
struct ObstacleBand {
  double min_height_m = 0.2;
  double max_height_m = 2.0;
};

// 255 where the static scenery has a surface in the band, 0 elsewhere; CV_8U, rows x cols. world_from_grid
// maps G into the world frame W (for a VO's odom frame: world_from_vehicle of the first frame).
cv::Mat true_obstacle_grid(const SimWorld& world, const CellGrid& grid,
                           const Eigen::Isometry3d& world_from_grid, const ObstacleBand& band);

struct DisturberCells {
  std::uint8_t id = 0;           // DisturberState::id
  std::vector<cv::Point> cells;  // (col, row), each once, sorted by row then col
};

// The same for each disturber of `frame` at its pose there: one entry per frame.disturbers, in that order.
void disturber_cells(const SimWorld& world, const GroundTruthFrame& frame, const CellGrid& grid,
                     const Eigen::Isometry3d& world_from_grid, const ObstacleBand& band,
                     std::vector<DisturberCells>& out);

}  // namespace ravon::mocks::sim
