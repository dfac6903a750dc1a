#pragma once
// The local ground, estimated from the map itself (off-road ground is not flat): on cells of
// GridParams::ground_cell_m, a low percentile of the lowest occupied voxels beneath them; then, at every
// ground cell, a plane through its neighbours' samples, refitted without the samples that stand above it
// (rocks, walls and bushes hide the ground beneath them), evaluated at the cell.
#include <limits>
#include <vector>

#include "local_map/params.hpp"

namespace ravon::local_map {

inline constexpr float kNoHeight = std::numeric_limits<float>::quiet_NaN();

class GroundSurface {
 public:
  // `lowest` holds, per fine cell (row-major, cols x rows of cell_m), the lowest occupied height, or NaN.
  void estimate(const std::vector<float>& lowest, int cols, int rows, const GridParams& params);
  // The ground's height at the centre of fine cell (col, row), bilinear between ground cells; NaN where no
  // ground cell near it had samples.
  float height(int col, int row) const;

 private:
  int factor_ = 1;  // fine cells per ground cell, along each axis
  int coarse_cols_ = 0, coarse_rows_ = 0;
  std::vector<float> samples_, ground_, scratch_;
};

}  // namespace ravon::local_map
