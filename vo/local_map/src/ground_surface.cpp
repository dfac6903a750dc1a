#include "local_map/ground_surface.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ravon::local_map {
namespace {

constexpr double kSamplePercentile = 0.2;  // below the median: a ground cell's voxels lie on and above it
constexpr int kRefits = 2;

}  // namespace

void GroundSurface::estimate(const std::vector<float>& lowest, int cols, int rows, const GridParams& params) {
  factor_ = std::max(1, static_cast<int>(std::lround(params.ground_cell_m / params.cell_m)));
  coarse_cols_ = (cols + factor_ - 1) / factor_;
  coarse_rows_ = (rows + factor_ - 1) / factor_;
  samples_.assign(static_cast<std::size_t>(coarse_cols_) * coarse_rows_, kNoHeight);
  for (int cr = 0; cr < coarse_rows_; ++cr) {
    for (int cc = 0; cc < coarse_cols_; ++cc) {
      scratch_.clear();
      for (int r = cr * factor_; r < std::min(rows, (cr + 1) * factor_); ++r)
        for (int c = cc * factor_; c < std::min(cols, (cc + 1) * factor_); ++c) {
          const float z = lowest[static_cast<std::size_t>(r) * cols + c];
          if (!std::isnan(z)) scratch_.push_back(z);
        }
      if (scratch_.empty()) continue;
      const auto nth = scratch_.begin() + static_cast<std::ptrdiff_t>(
                                              kSamplePercentile * static_cast<double>(scratch_.size() - 1));
      std::nth_element(scratch_.begin(), nth, scratch_.end());
      samples_[static_cast<std::size_t>(cr) * coarse_cols_ + cc] = *nth;
    }
  }

  const int radius = params.ground_radius_cells;
  ground_.assign(samples_.size(), kNoHeight);
  for (int cr = 0; cr < coarse_rows_; ++cr) {
    for (int cc = 0; cc < coarse_cols_; ++cc) {
      // z = a + b dc + c dr, in ground cells; a is the height at this cell.
      double limit = std::numeric_limits<double>::infinity();
      Eigen::Vector3d plane = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
      for (int fit = 0; fit <= kRefits; ++fit) {
        Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
        Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
        int used = 0;
        for (int r = std::max(0, cr - radius); r <= std::min(coarse_rows_ - 1, cr + radius); ++r)
          for (int c = std::max(0, cc - radius); c <= std::min(coarse_cols_ - 1, cc + radius); ++c) {
            const float z = samples_[static_cast<std::size_t>(r) * coarse_cols_ + c];
            if (std::isnan(z)) continue;
            const Eigen::Vector3d x(1.0, c - cc, r - cr);
            if (fit > 0 && static_cast<double>(z) - plane.dot(x) > limit) continue;
            normal += x * x.transpose();
            rhs += x * z;
            ++used;
          }
        if (used == 0) break;
        if (used < 3) {
          // Too few for a slope: a level ground at their mean.
          plane = Eigen::Vector3d(rhs.x() / used, 0, 0);
        } else {
          const Eigen::LDLT<Eigen::Matrix3d> solver(normal);
          if (solver.info() != Eigen::Success || solver.rcond() < 1e-9)
            plane = Eigen::Vector3d(rhs.x() / used, 0, 0);
          else
            plane = solver.solve(rhs);
        }
        limit = params.ground_outlier_m;
      }
      ground_[static_cast<std::size_t>(cr) * coarse_cols_ + cc] = static_cast<float>(plane.x());
    }
  }
}

float GroundSurface::height(int col, int row) const {
  // Ground cell centres sit at fine coordinate (k + 0.5) * factor - 0.5.
  const double x = (col + 0.5) / factor_ - 0.5;
  const double y = (row + 0.5) / factor_ - 0.5;
  const int c0 = std::clamp(static_cast<int>(std::floor(x)), 0, coarse_cols_ - 1);
  const int r0 = std::clamp(static_cast<int>(std::floor(y)), 0, coarse_rows_ - 1);
  const int c1 = std::min(c0 + 1, coarse_cols_ - 1);
  const int r1 = std::min(r0 + 1, coarse_rows_ - 1);
  const double fx = std::clamp(x - c0, 0.0, 1.0);
  const double fy = std::clamp(y - r0, 0.0, 1.0);
  double sum = 0, weight = 0;
  for (const auto& [c, r, w] : {std::tuple{c0, r0, (1 - fx) * (1 - fy)}, std::tuple{c1, r0, fx * (1 - fy)},
                                std::tuple{c0, r1, (1 - fx) * fy}, std::tuple{c1, r1, fx * fy}}) {
    const float z = ground_[static_cast<std::size_t>(r) * coarse_cols_ + c];
    if (std::isnan(z) || w <= 0) continue;
    sum += w * static_cast<double>(z);
    weight += w;
  }
  return weight > 0 ? static_cast<float>(sum / weight) : kNoHeight;
}

}  // namespace ravon::local_map
