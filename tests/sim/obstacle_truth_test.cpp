// True obstacle grids: the static scenery within a height band, and the cells the disturbers cover.
#include "mocks/sim/obstacle_truth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "sim_test_config.hpp"

namespace ravon::mocks::sim {
namespace {

constexpr double kCellM = 0.1;

std::unique_ptr<SimWorld> created_world(const SimConfig& config) {
  auto world = SimWorld::create(config);
  EXPECT_TRUE(world) << world.error().message;
  return world ? std::move(*world) : nullptr;
}

std::vector<Eigen::Vector2d> path_of(const SimWorld& world) {
  std::vector<Eigen::Vector2d> path;
  for (const hal::StampedPose& pose : world.vehicle_trajectory())
    path.emplace_back(pose.pose.translation[0], pose.pose.translation[1]);
  return path;
}

// 60 x 60 m around the middle of the drive, in W.
CellGrid grid_around(const std::vector<Eigen::Vector2d>& path) {
  Eigen::Vector2d low = path.front(), high = path.front();
  for (const Eigen::Vector2d& p : path) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const Eigen::Vector2d middle = (low + high) / 2;
  return {std::round(middle.x()) - 30, std::round(middle.y()) - 30, kCellM, 600, 600};
}

Eigen::Vector2d cell_centre(const CellGrid& grid, int col, int row) {
  return {grid.origin_x + (col + 0.5) * grid.cell_m, grid.origin_y + (row + 0.5) * grid.cell_m};
}

// One world and its default grid for all tests of the suite (building them takes most of the time).
class StaticObstacles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = created_world(testing::small_config(1, Scenario::kTrack20));
    if (!world_) return;
    path_ = path_of(*world_);
    grid_ = grid_around(path_);
    marks_ = true_obstacle_grid(*world_, grid_, Eigen::Isometry3d::Identity(), ObstacleBand{});
  }
  static void TearDownTestSuite() { world_.reset(); }
  void SetUp() override { ASSERT_TRUE(world_); }

  static inline std::unique_ptr<SimWorld> world_;
  static inline std::vector<Eigen::Vector2d> path_;
  static inline CellGrid grid_;
  static inline cv::Mat marks_;
};

TEST_F(StaticObstacles, SceneryIsMarkedAndTheDrivenCorridorIsFree) {
  ASSERT_EQ(marks_.type(), CV_8U);
  ASSERT_EQ(marks_.rows, grid_.rows);
  ASSERT_EQ(marks_.cols, grid_.cols);
  const int marked = cv::countNonZero(marks_);
  EXPECT_GT(marked, 2000);
  EXPECT_LT(marked, marks_.rows * marks_.cols / 2);
  for (int row = 0; row < marks_.rows; ++row)
    for (int col = 0; col < marks_.cols; ++col) {
      const std::uint8_t mark = marks_.at<std::uint8_t>(row, col);
      ASSERT_TRUE(mark == 0 || mark == 255);
      if (mark == 0) continue;
      double nearest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& p : path_)
        nearest = std::min(nearest, (p - cell_centre(grid_, col, row)).norm());
      EXPECT_GT(nearest, 1.0) << "cell (" << col << ", " << row << ") on the driven path";
    }
}

TEST_F(StaticObstacles, TheBandSelectsHeightsAboveTheTerrain) {
  const auto grid_in = [&](double low, double high) {
    return true_obstacle_grid(*world_, grid_, Eigen::Isometry3d::Identity(), ObstacleBand{low, high});
  };
  // Every sample falls in one of two bands that split the default one.
  const cv::Mat lower = grid_in(0.2, 1.0);
  const cv::Mat upper = grid_in(1.0, 2.0);
  EXPECT_GT(cv::countNonZero(lower), 0);
  EXPECT_GT(cv::countNonZero(upper), 0);
  EXPECT_EQ(cv::countNonZero((lower | upper) != marks_), 0);
  // Tree crowns reach above 2 m, and nothing reaches 20 m.
  EXPECT_GT(cv::countNonZero(grid_in(2.0, 20.0) & ~marks_), 0);
  EXPECT_EQ(cv::countNonZero(grid_in(20.0, 100.0)), 0);
}

TEST_F(StaticObstacles, MovingTheGridFrameMovesTheMarksTheOtherWay) {
  // G 3 m along x and 2 m down y of W (and 5 m up, which the band, measured in W, ignores).
  Eigen::Isometry3d world_from_grid = Eigen::Isometry3d::Identity();
  world_from_grid.translation() = Eigen::Vector3d(3.0, -2.0, 5.0);
  const cv::Mat moved = true_obstacle_grid(*world_, grid_, world_from_grid, ObstacleBand{});
  const cv::Rect overlap_before(30, 0, grid_.cols - 30, grid_.rows - 20);
  const cv::Rect overlap_after(0, 20, grid_.cols - 30, grid_.rows - 20);
  const cv::Mat differ = marks_(overlap_before) != moved(overlap_after);
  const int marked = cv::countNonZero(marks_(overlap_before));
  ASSERT_GT(marked, 1000);
  // Samples right on a cell border may round either way.
  EXPECT_LE(cv::countNonZero(differ), marked / 200);
}

TEST(DisturberObstacles, CellsLieAroundEachDisturberAndAWalkerCoversItsFootprint) {
  SimConfig config = testing::small_config(1, Scenario::kTrack20);
  config.disturbers.coverage = 0.25;
  auto world = created_world(config);
  ASSERT_TRUE(world);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(world->next_frame());
  auto frame = world->next_frame();
  ASSERT_TRUE(frame);
  const GroundTruthFrame& truth = frame->truth;
  ASSERT_EQ(truth.disturbers.size(), 8u);

  // 100 x 100 m in the vehicle's frame at this time.
  const CellGrid grid{-50, -50, kCellM, 1000, 1000};
  std::vector<DisturberCells> cells;
  disturber_cells(*world, truth, grid, truth.world_from_vehicle, ObstacleBand{}, cells);
  ASSERT_EQ(cells.size(), truth.disturbers.size());
  int walkers = 0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const DisturberState& state = truth.disturbers[k];
    EXPECT_EQ(cells[k].id, state.id);
    const Eigen::Vector3d at = truth.world_from_vehicle.inverse() * state.world_from_object.translation();
    double farthest = 0;
    for (const cv::Point& cell : cells[k].cells)
      farthest = std::max(farthest, (cell_centre(grid, cell.x, cell.y) - at.head<2>()).norm());
    EXPECT_LT(farthest, 3.0) << to_string(state.kind) << " " << int{state.id};
    if (state.kind != DisturberKind::kWalker) continue;
    ++walkers;
    // 0.3 x 0.54 m: 16 cells when aligned with the grid, more where it lies across cell borders.
    EXPECT_GE(cells[k].cells.size(), 12u) << "walker " << int{state.id};
    EXPECT_LE(cells[k].cells.size(), 40u) << "walker " << int{state.id};
    EXPECT_LT(farthest, 0.5) << "walker " << int{state.id};
  }
  EXPECT_EQ(walkers, 3);
}

TEST(DisturberObstacles, NoDisturbersGiveNoCells) {
  auto world = created_world(testing::small_config(1, Scenario::kTrack20));
  ASSERT_TRUE(world);
  auto frame = world->next_frame();
  ASSERT_TRUE(frame);
  std::vector<DisturberCells> cells(2);
  disturber_cells(*world, frame->truth, CellGrid{-10, -10, kCellM, 200, 200}, Eigen::Isometry3d::Identity(),
                  ObstacleBand{}, cells);
  EXPECT_TRUE(cells.empty());
}

}  // namespace
}  // namespace ravon::mocks::sim
