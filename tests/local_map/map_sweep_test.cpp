// The local map on the simulated track20 at 640x480 with 25 % disturbers (seed 1): the map
// built from the filter-on VO, with the gate's wrong-flow masking and without it, scored by
// ravon-sweep's MapScore against the simulator's obstacles. About 35 s: label slow.
#include <gtest/gtest.h>

#include "sweep_run.hpp"

namespace {

TEST(LocalMapOnTheSimulator, HasNoGhostsAndTheMaskingBuysPrecision) {
  const ravon::sweep::RunOptions options{.scenario = ravon::mocks::sim::Scenario::kTrack20,
                                         .seed = 1,
                                         .coverage = 0.25,
                                         .width = 640,
                                         .height = 480,
                                         .overlay_dir = {},
                                         .oracle = false,
                                         .estimator = ravon::vo::Estimator::kTwoFrame,
                                         .map = true,
                                         .map_picture_dir = ::testing::TempDir()};
  const auto cell = ravon::sweep::run_cell(options);
  ASSERT_TRUE(cell) << cell.error().message;
  ASSERT_TRUE(cell->map && cell->map_unmasked);
  const ravon::sweep::MapCellResult& map = *cell->map;
  ASSERT_GT(map.ghost_checks, 1000);
  ASSERT_GT(map.true_obstacles, 300);
  EXPECT_LE(map.ghost_share(), 0.02);
  // Floors against a regression, below the 0.85 / 0.75: seed 1 meets those within a cell (0.91 /
  // 0.80), seed 2 does not (0.82 / 0.77).
  EXPECT_GE(map.tolerant_precision(), 0.75);
  EXPECT_GE(map.tolerant_recall(), 0.70);
  // What the masking buys: fewer false obstacles and fewer ghosts than the same map without it.
  EXPECT_GT(map.precision(), cell->map_unmasked->precision());
  EXPECT_LE(map.ghosts, cell->map_unmasked->ghosts);
  // At least 2 updates a second of drive (10 Hz frames).
  EXPECT_GE(map.updates * 10 / 2, cell->on.frames - 10);
}

}  // namespace
