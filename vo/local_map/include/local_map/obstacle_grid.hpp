#pragma once
// The 2D obstacle grid around the vehicle, projected from the 3D map: a cell is occupied where occupied
// voxels stand between GridParams::min_height_m and max_height_m above the local ground (GroundSurface), free
// where the map saw its ground or the air above it and nothing in that band, and unknown elsewhere. The grid
// is axis-aligned in the odom frame, its origin snapped to whole cells so that cells stay put as it moves.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "local_map/ground_surface.hpp"
#include "local_map/occupancy_map.hpp"
#include "local_map/params.hpp"

namespace ravon::local_map {

enum CellState : std::int8_t {
  kUnknown = -1,
  kFree = 0,
  kOccupied = 100
};  // nav_msgs/OccupancyGrid's values

struct ObstacleGrid {
  double origin_x = 0, origin_y = 0;  // odom, the outer corner of cell (0, 0)
  double cell_m = 0;
  int cols = 0, rows = 0;
  std::vector<std::int8_t> cells;  // row-major from the origin: row along y, column along x
  std::vector<float> ground;       // the ground's height per cell (NaN: unknown)

  std::int8_t at(int col, int row) const { return cells[static_cast<std::size_t>(row) * cols + col]; }
  // The cell holding odom point (x, y), if the grid has it.
  bool cell_of(double x, double y, int& col, int& row) const;
};

class GridProjector {
 public:
  explicit GridProjector(const GridParams& params) : params_(params) {}

  // The grid centred on `vehicle` (odom); `out` is refilled, its buffers reused.
  void project(const OccupancyMap& map, const Eigen::Vector3d& vehicle, ObstacleGrid& out);

 private:
  struct Leaf {
    double x, y, z, size;
  };
  GridParams params_;
  std::vector<Leaf> occupied_;
  std::vector<float> lowest_, free_low_, free_high_;
  GroundSurface ground_;
};

}  // namespace ravon::local_map
