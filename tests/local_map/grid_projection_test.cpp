#include <gtest/gtest.h>

#include <cmath>

#include "local_map/obstacle_grid.hpp"
#include "local_map/occupancy_map.hpp"
#include "map_scene.hpp"

namespace ravon::local_map {
namespace {

using testing::add_box;
using testing::add_ground;
using testing::camera_looking_along_x;
using testing::in_camera;

constexpr double kRange = 15;

struct Mapped {
  OccupancyMap map{OccupancyParams{}};
  GridProjector projector{GridParams{}};
  ObstacleGrid grid;

  void insert(const std::vector<Eigen::Vector3d>& points, const Eigen::Isometry3d& camera, int times = 3) {
    for (int i = 0; i < times; ++i) map.insert(in_camera(points, camera), camera, kRange);
  }
  std::int8_t at(double x, double y) const {
    int col = 0, row = 0;
    EXPECT_TRUE(grid.cell_of(x, y, col, row)) << x << ", " << y;
    return grid.at(col, row);
  }
  int count(double x0, double x1, double y0, double y1, std::int8_t state) const {
    int n = 0;
    for (double x = x0 + 0.05; x < x1; x += 0.1)
      for (double y = y0 + 0.05; y < y1; y += 0.1) n += at(x, y) == state;
    return n;
  }
};

TEST(GridProjection, KnownPointsGiveKnownCells) {
  std::vector<Eigen::Vector3d> points;
  add_ground(points, 1, 12, -4, 4);
  add_box(points, 6.0, 6.6, -1.0, 1.0, 0.0, 1.0);
  const Eigen::Isometry3d camera = camera_looking_along_x({0, 0, 1.5});
  Mapped m;
  m.insert(points, camera);
  m.projector.project(m.map, Eigen::Vector3d::Zero(), m.grid);

  EXPECT_EQ(m.grid.cols, 400);
  EXPECT_EQ(m.grid.rows, 400);
  EXPECT_DOUBLE_EQ(m.grid.origin_x, -20);
  // The box's footprint, all 6 x 20 cells of it.
  EXPECT_EQ(m.count(6.0, 6.6, -1.0, 1.0, kOccupied), 6 * 20);
  // The ground in front of it and beside it is free, nothing else is occupied there.
  EXPECT_EQ(m.count(2.0, 5.8, -3.0, 3.0, kFree), 38 * 60);
  EXPECT_EQ(m.count(6.8, 11.8, 1.5, 3.5, kFree), 50 * 20);
  // Behind the camera nothing was seen.
  EXPECT_EQ(m.count(-10, -1, -3, 3, kUnknown), 90 * 60);
  // The ground was estimated at 0 where it was seen.
  int col = 0, row = 0;
  ASSERT_TRUE(m.grid.cell_of(4.0, 2.0, col, row));
  EXPECT_NEAR(m.grid.ground[static_cast<std::size_t>(row) * m.grid.cols + col], 0.0, 0.06);
}

TEST(GridProjection, AnObjectLowerThanTheMinimumHeightIsGround) {
  std::vector<Eigen::Vector3d> points;
  add_ground(points, 1, 12, -4, 4);
  add_box(points, 6.0, 6.6, -1.0, 1.0, 0.0, 0.1);
  const Eigen::Isometry3d camera = camera_looking_along_x({0, 0, 1.5});
  Mapped m;
  m.insert(points, camera);
  m.projector.project(m.map, Eigen::Vector3d::Zero(), m.grid);
  EXPECT_EQ(m.count(1.0, 12.0, -4.0, 4.0, kOccupied), 0);
}

TEST(GridProjection, GroundOnASlopeIsGroundAndABoxOnItAnObstacle) {
  constexpr double kSlope = 0.2;  // 11 degrees: the far end of the ground stands 2.4 m above the vehicle
  std::vector<Eigen::Vector3d> points;
  add_ground(points, 1, 12, -4, 4, kSlope);
  add_box(points, 8.0, 8.6, -0.5, 0.5, kSlope * 8.0, 0.6);
  const Eigen::Isometry3d camera = camera_looking_along_x({0, 0, 1.5});
  Mapped m;
  m.insert(points, camera);
  m.projector.project(m.map, Eigen::Vector3d::Zero(), m.grid);

  EXPECT_EQ(m.count(2.0, 7.8, -3.0, 3.0, kOccupied), 0);
  EXPECT_GT(m.count(2.0, 7.8, -3.0, 3.0, kFree), 58 * 60 * 95 / 100);
  EXPECT_EQ(m.count(8.0, 8.6, -0.5, 0.5, kOccupied), 6 * 10);
  for (const double x : {3.0, 5.0, 7.0, 10.0}) {
    int col = 0, row = 0;
    ASSERT_TRUE(m.grid.cell_of(x, 2.5, col, row));
    EXPECT_NEAR(m.grid.ground[static_cast<std::size_t>(row) * m.grid.cols + col], kSlope * (x + 0.05), 0.08)
        << "x " << x;
  }
}

TEST(GridProjection, AnObjectThatMovesAwayClears) {
  std::vector<Eigen::Vector3d> ground;
  // Off the voxel borders and centres: rays along one never cross the voxels beside it.
  add_ground(ground, 1.033, 12, -3.967, 4, 0, 0.05);
  // Trees behind it: the rays to them clear where its upper half stood.
  add_box(ground, 13.0, 13.2, -4.0, 4.0, 0.0, 3.0, 0.1);
  std::vector<Eigen::Vector3d> with_walker = ground;
  add_box(with_walker, 5.0, 5.3, -0.3, 0.3, 0.0, 1.8);
  const Eigen::Isometry3d camera = camera_looking_along_x({0.013, 0.037, 1.5});
  Mapped m;
  m.insert(with_walker, camera);
  m.projector.project(m.map, Eigen::Vector3d::Zero(), m.grid);
  ASSERT_EQ(m.count(5.0, 5.3, -0.3, 0.3, kOccupied), 3 * 6);

  // It has walked away: the rays to the ground behind it pass through where it stood.
  m.insert(ground, camera, 14);
  m.projector.project(m.map, Eigen::Vector3d::Zero(), m.grid);
  EXPECT_EQ(m.count(5.0, 5.3, -0.3, 0.3, kOccupied), 0);
  EXPECT_EQ(m.count(5.0, 5.3, -0.3, 0.3, kFree), 3 * 6);
}

TEST(GridProjection, AnObstacleLeftBehindStaysAndTheMapIsBounded) {
  OccupancyParams params;
  Mapped m;
  std::vector<Eigen::Vector3d> rock;
  add_ground(rock, 4, 8, -2, 2);
  add_box(rock, 6.0, 6.5, 1.0, 1.5, 0.0, 0.8);
  m.insert(rock, camera_looking_along_x({0, 0, 1.5}));

  std::size_t leaves_at_60 = 0;
  for (double x = 0; x <= 120; x += 2.0) {
    std::vector<Eigen::Vector3d> ahead;
    add_ground(ahead, x + 2, x + 12, -4, 4, 0, 0.2);
    const Eigen::Isometry3d camera = camera_looking_along_x({x, 0, 1.5});
    m.insert(ahead, camera, 1);
    m.map.keep_around(Eigen::Vector3d(x, 0, 0));
    if (x == 60) leaves_at_60 = m.map.leaves();
    if (x == 26) {
      // 20 m on, the rock is behind the camera and still in the grid.
      m.projector.project(m.map, Eigen::Vector3d(x, 0, 0), m.grid);
      EXPECT_EQ(m.count(6.0, 6.5, 1.0, 1.5, kOccupied), 25);
    }
  }
  // Nothing is kept beyond the box around the vehicle, and the leaf count stops growing.
  for (auto it = m.map.tree().begin_leafs(), end = m.map.tree().end_leafs(); it != end; ++it)
    EXPECT_LE(std::abs(it.getX() - 120.0), params.extent_m / 2 + params.prune_every_m + 0.1);
  EXPECT_LT(m.map.leaves(), leaves_at_60 * 5 / 4);
}

}  // namespace
}  // namespace ravon::local_map
