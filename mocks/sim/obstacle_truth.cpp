#include "mocks/sim/obstacle_truth.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "mesh.hpp"
#include "renderer.hpp"

namespace ravon::mocks::sim {
namespace {

// Calls mark(col, row) for every sample of `mesh` (placed in W by world_from_mesh) that lies in the band
// and inside the grid; a cell may be marked many times.
template <typename Mark>
void sample_mesh(const Mesh& mesh, const Eigen::Isometry3d& world_from_mesh, const Terrain& terrain,
                 const CellGrid& grid, const Eigen::Isometry3d& world_from_grid, const ObstacleBand& band,
                 const Mark& mark) {
  const Eigen::Isometry3d grid_from_mesh = world_from_grid.inverse() * world_from_mesh;
  const double spacing = grid.cell_m / 3;
  // Grid coordinates in cells, relative to the origin.
  const auto cell_x = [&](double x) { return (x - grid.origin_x) / grid.cell_m; };
  const auto cell_y = [&](double y) { return (y - grid.origin_y) / grid.cell_m; };
  const auto sample = [&](const Eigen::Vector3d& in_world, const Eigen::Vector3d& in_grid) {
    const double col = std::floor(cell_x(in_grid.x()));
    const double row = std::floor(cell_y(in_grid.y()));
    if (col < 0 || row < 0 || col >= grid.cols || row >= grid.rows) return;
    const double above = in_world.z() - terrain.height(in_world.x(), in_world.y());
    if (above >= band.min_height_m && above <= band.max_height_m)
      mark(static_cast<int>(col), static_cast<int>(row));
  };
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    std::array<Eigen::Vector3d, 3> world, in_grid;
    for (std::size_t k = 0; k < 3; ++k) {
      const Vertex& v = mesh.vertices[mesh.indices[i + k]];
      const Eigen::Vector3d p(static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z));
      world[k] = world_from_mesh * p;
      in_grid[k] = grid_from_mesh * p;
    }
    const double x0 = std::min({in_grid[0].x(), in_grid[1].x(), in_grid[2].x()});
    const double x1 = std::max({in_grid[0].x(), in_grid[1].x(), in_grid[2].x()});
    const double y0 = std::min({in_grid[0].y(), in_grid[1].y(), in_grid[2].y()});
    const double y1 = std::max({in_grid[0].y(), in_grid[1].y(), in_grid[2].y()});
    if (cell_x(x1) < 0 || cell_y(y1) < 0 || cell_x(x0) >= grid.cols || cell_y(y0) >= grid.rows) continue;

    // A lattice along the edges from vertex 0, n_b steps towards vertex 1 and n_c towards vertex 2, and the
    // far edge sampled at the same steps.
    const Eigen::Vector3d wb = world[1] - world[0], wc = world[2] - world[0];
    const Eigen::Vector3d gb = in_grid[1] - in_grid[0], gc = in_grid[2] - in_grid[0];
    const int n_b = std::max(1, static_cast<int>(std::ceil(wb.norm() / spacing)));
    const int n_c = std::max(1, static_cast<int>(std::ceil(wc.norm() / spacing)));
    for (int b = 0; b <= n_b; ++b) {
      const double s = static_cast<double>(b) / n_b;
      for (int c = 0; b * n_c + c * n_b <= n_b * n_c; ++c) {
        const double t = static_cast<double>(c) / n_c;
        sample(world[0] + s * wb + t * wc, in_grid[0] + s * gb + t * gc);
      }
      sample(world[0] + s * wb + (1 - s) * wc, in_grid[0] + s * gb + (1 - s) * gc);
    }
  }
}

}  // namespace

cv::Mat true_obstacle_grid(const SimWorld& world, const CellGrid& grid,
                           const Eigen::Isometry3d& world_from_grid, const ObstacleBand& band) {
  cv::Mat marks(grid.rows, grid.cols, CV_8U, cv::Scalar(0));
  sample_mesh(world.scenery(), Eigen::Isometry3d::Identity(), world.terrain(), grid, world_from_grid, band,
              [&](int col, int row) { marks.at<std::uint8_t>(row, col) = 255; });
  return marks;
}

void disturber_cells(const SimWorld& world, const GroundTruthFrame& frame, const CellGrid& grid,
                     const Eigen::Isometry3d& world_from_grid, const ObstacleBand& band,
                     std::vector<DisturberCells>& out) {
  out.resize(frame.disturbers.size());
  const std::vector<MovingMesh>& meshes = world.disturber_meshes();
  for (std::size_t k = 0; k < frame.disturbers.size(); ++k) {
    const DisturberState& state = frame.disturbers[k];
    DisturberCells& result = out[k];
    result.id = state.id;
    result.cells.clear();
    const auto mesh = std::find_if(meshes.begin(), meshes.end(),
                                   [&](const MovingMesh& moving) { return moving.id == state.id; });
    if (mesh == meshes.end()) continue;
    sample_mesh(mesh->mesh, state.world_from_object, world.terrain(), grid, world_from_grid, band,
                [&](int col, int row) { result.cells.emplace_back(col, row); });
    const auto row_major = [](const cv::Point& a, const cv::Point& b) {
      return a.y != b.y ? a.y < b.y : a.x < b.x;
    };
    std::sort(result.cells.begin(), result.cells.end(), row_major);
    result.cells.erase(std::unique(result.cells.begin(), result.cells.end()), result.cells.end());
  }
}

}  // namespace ravon::mocks::sim
