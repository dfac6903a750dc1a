// Issue 9's bar on real images, on the KITTI 06 excerpt in ../shared/data (skipped when it is absent):
// with wheel odometry derived from the ground truth and 25 % of the image pasted with moving disturbers,
// the filter-on run stays within 1.5 x the end-point drift of its own run on the clean images. The default
// seeds (1) are checked; other paste seeds do not reach the bar (apps/ravon-kitti-filter/README.md): there
// the patches hide most of the background's features, which even textureless occluders of the same size do.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <vector>

#include "kitti_output.hpp"
#include "kitti_run.hpp"
#include "test_support/shared_data.hpp"

namespace ravon::kitti_filter {
namespace {

using test_support::shared_data;

TEST(KittiFilterRegression, FilterOnAt25PercentPastedStaysWithinOneAndAHalfTimesCleanDrift) {
  const auto folder = shared_data() / "kitti/sequences/06";
  if (!std::filesystem::exists(folder))
    GTEST_SKIP() << "no KITTI excerpt at " << folder << " (set RAVON_SHARED_DATA)";
  RunOptions options;  // every default: derived-odometry errors, paste, and the vo library's gate
  options.sequence = folder;
  options.oracle = true;
  auto run = KittiFilterRun::create(options);
  ASSERT_TRUE(run) << run.error().message;
  ASSERT_EQ(run->frames(), 51u);
  std::vector<CellResult> cells;
  for (const double coverage : {0.0, 0.25}) {
    auto cell = run->run_cell(coverage);
    ASSERT_TRUE(cell) << cell.error().message;
    cells.push_back(*cell);
  }
  print_table(std::cout, *run, cells);
  const CellResult& pasted = cells[1];
  EXPECT_NEAR(pasted.coverage_measured, 0.25, 0.02);
  const auto b = bar(cells);
  ASSERT_TRUE(b);
  RecordProperty("clean_drift_percent", std::to_string(b->clean_drift_percent));
  RecordProperty("pasted_drift_percent", std::to_string(b->drift_percent));
  EXPECT_TRUE(b->met()) << b->drift_percent << " % against " << b->clean_drift_percent << " % clean";
  EXPECT_EQ(pasted.on.failures, 0);
  // Vision alone follows the disturbers; the filter is what keeps the pose.
  EXPECT_LT(pasted.on.end_drift_percent, pasted.off.end_drift_percent / 10);
  // The pasted disturbers must be a real test: most of their tracks are truly wrong flow, and the gate
  // rejects them.
  EXPECT_GT(pasted.on.truly_wrong, 1000);
  EXPECT_GT(pasted.on.recall(), 0.9);
  // The oracle control drops exactly the tracks on a patch, the rule the scores use.
  ASSERT_TRUE(pasted.oracle);
  EXPECT_GT(pasted.oracle->truly_wrong, 1000);
  EXPECT_EQ(pasted.oracle->recall(), 1.0);
  EXPECT_EQ(pasted.oracle->precision(), 1.0);
  EXPECT_EQ(pasted.oracle->inliers_on_paste, 0);

  // The step log's errors against the ground truth: on clean images vision's steps are a small share of a
  // step, and every filter-on step after the first carries its prior's error.
  const CellResult& clean = cells[0];
  std::vector<double> vision;
  for (const FrameRow& f : clean.frame_log) {
    if (f.frame == 0) continue;
    EXPECT_EQ(f.prior.has_value(), f.mode != eval::FilterMode::kOff) << "frame " << f.frame;
    if (f.mode == eval::FilterMode::kOff) vision.push_back(f.step.translation_m);
  }
  ASSERT_EQ(vision.size(), run->frames() - 1);
  std::ranges::nth_element(vision, vision.begin() + static_cast<std::ptrdiff_t>(vision.size() / 2));
  EXPECT_LT(vision[vision.size() / 2], 0.05 * clean.off.path_length_m / static_cast<double>(vision.size()));
}

}  // namespace
}  // namespace ravon::kitti_filter
