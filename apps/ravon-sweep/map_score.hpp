#pragma once
// Scores the local obstacle map (issue 22) against the simulator's truth, on a raster over the whole drive in
// the odom frame (the vehicle at the first frame), which holds each cell's last state while the local map
// had it.
//  - Accuracy: obstacle-cell precision and recall over the cells within 10 m of the driven path that the
//    camera saw (a true depth pixel of the static world, within the map's range, fell in them). Strict, and
//    with one cell of tolerance (a predicted cell next to a true one counts, and the other way round).
//  - Ghosts: every cell that a disturber covered while it was in view is checked once, 2 s after it was last
//    covered; it is a ghost if the map then holds it occupied (true static obstacles are left out).
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "local_map/obstacle_grid.hpp"
#include "local_map/params.hpp"
#include "mocks/sim/obstacle_truth.hpp"
#include "mocks/sim/world.hpp"

namespace ravon::sweep {

struct MapCellResult {
  long scored_cells = 0;  // seen and near the path
  long true_obstacles = 0, predicted_obstacles = 0, hits = 0;
  long predicted_near_true = 0, true_near_predicted = 0;  // the one-cell tolerance's counts
  long ghost_checks = 0, ghosts = 0;
  int updates = 0;
  double median_update_ms = 0;
  double precision() const { return ratio(hits, predicted_obstacles); }
  double recall() const { return ratio(hits, true_obstacles); }
  double tolerant_precision() const { return ratio(predicted_near_true, predicted_obstacles); }
  double tolerant_recall() const { return ratio(true_near_predicted, true_obstacles); }
  double ghost_share() const { return ghost_checks > 0 ? ratio(ghosts, ghost_checks) : 0.0; }

 private:
  static double ratio(long a, long b) {
    return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 1.0;
  }
};

class MapScore {
 public:
  MapScore(const mocks::sim::SimWorld& world, const Eigen::Isometry3d& world_from_odom,
           const local_map::LocalMapParams& params);

  // Every rendered frame: what the camera saw, the true path, and the cells the disturbers in view covered.
  void observe(const mocks::sim::GroundTruthFrame& truth);
  // Every map update, at the frame's true time.
  void on_map(const local_map::ObstacleGrid& grid, std::int64_t t_ns, double update_ms);
  MapCellResult finish();
  // After finish(): the scored region as a picture, north up: hits green, false obstacles red, missed ones
  // blue, free cells white, unknown grey, the rest (not scored) dark; the path black.
  cv::Mat comparison() const;

 private:
  std::size_t index(int col, int row) const { return static_cast<std::size_t>(row) * cells_.cols + col; }

  const mocks::sim::SimWorld& world_;
  Eigen::Isometry3d world_from_odom_, odom_from_world_;
  double range_m_;
  mocks::sim::CellGrid cells_;
  mocks::sim::ObstacleBand band_;
  cv::Mat truth_;  // 255: a static obstacle
  cv::Mat seen_;   // 255: the camera saw the static world there
  cv::Mat path_;   // 255: the true vehicle path
  cv::Mat state_;  // the map's last state: 0 unknown, 1 free, 2 occupied
  std::vector<std::int64_t> last_covered_ns_;
  std::vector<std::size_t> pending_;  // covered cells not yet checked
  std::vector<std::uint8_t> is_pending_;
  std::vector<mocks::sim::DisturberCells> covered_;
  std::vector<double> update_ms_;
  cv::Mat scored_;
  MapCellResult result_;
};

}  // namespace ravon::sweep
