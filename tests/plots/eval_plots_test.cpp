// ravon-eval's plots from known trajectories: the CSVs hold what the plots show (the top view's axes chosen
// by the frame, each pose's error, the segment lengths), and each PNG has its script's size.
#include "eval_plots.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "error_timeline_plot.hpp"
#include "plot_test_support.hpp"
#include "segment_plot.hpp"
#include "top_view_plot.hpp"
#include "trajectory_error_plot.hpp"

namespace ravon::eval {
namespace {

using plots::testing::first_line;
using plots::testing::gnuplot_on_path;
using plots::testing::kNoGnuplot;
using plots::testing::png_size;
using plots::testing::read_text;
using plots::testing::ScratchFolder;

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

// A drive in a vehicle frame (z up): 20 m along x, then 20 m along y, a pose every metre.
Trajectory vehicle_drive() {
  Trajectory drive;
  for (int i = 0; i <= 20; ++i) drive.push_back(at(i, 0, 0));
  for (int i = 1; i <= 20; ++i) drive.push_back(at(20, i, 0));
  return drive;
}

// The truth with pose i moved 0.1 i m up (z): its translation error is 0.1 i m.
Trajectory rising(const Trajectory& truth) {
  Trajectory estimate = truth;
  for (std::size_t i = 0; i < estimate.size(); ++i)
    estimate[i].translation().z() += 0.1 * static_cast<double>(i);
  return estimate;
}

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::vector<std::string> lines;
  std::istringstream text(read_text(file));
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  return lines;
}

TEST(TopView, AVehicleFrameIsSeenAsXAgainstYInMetresAtEqualScale) {
  ScratchFolder folder;
  const auto status = write_top_view(folder.path() / "top_view.png", rising(vehicle_drive()), vehicle_drive(),
                                     "drive", "wheel odometry");
  ASSERT_TRUE(status) << status.error().message;
  EXPECT_EQ(first_line(folder.path() / "top_view.csv"),
            "estimate_x_m,estimate_y_m,reference_x_m,reference_y_m");
  const std::vector<std::string> rows = lines_of(folder.path() / "top_view.csv");
  ASSERT_EQ(rows.size(), 42u);
  EXPECT_EQ(rows.back(), "20.0000,20.0000,20.0000,20.0000");
  const std::string script = read_text(folder.path() / "top_view.gp");
  for (const char* line : {"set xlabel 'x [m]'", "set ylabel 'y [m]'", "set size ratio -1",
                           "title 'wheel odometry'", "title 'estimate'", "set title 'drive'"}) {
    EXPECT_NE(script.find(line), std::string::npos) << line << " missing from\n" << script;
  }
}

TEST(TopView, ACameraFrameMovingAlongZIsSeenAsXAgainstZ) {
  ScratchFolder folder;
  Trajectory forward;
  for (int i = 0; i <= 30; ++i) forward.push_back(at(0.1 * i, 0.02 * i, i));
  ASSERT_TRUE(write_top_view(folder.path() / "top.png", forward, forward, "camera"));
  EXPECT_EQ(first_line(folder.path() / "top.csv"), "estimate_x_m,estimate_z_m,reference_x_m,reference_z_m");
  EXPECT_NE(read_text(folder.path() / "top.gp").find("set ylabel 'z [m]'"), std::string::npos);
}

TEST(TopView, TheShorterTrajectorysFieldsAreEmptyPastItsEnd) {
  ScratchFolder folder;
  const Trajectory reference = vehicle_drive();
  const Trajectory estimate(reference.begin(), reference.begin() + 3);
  ASSERT_TRUE(write_top_view(folder.path() / "top.png", estimate, reference, "short"));
  const std::vector<std::string> rows = lines_of(folder.path() / "top.csv");
  ASSERT_EQ(rows.size(), reference.size() + 1);
  EXPECT_EQ(rows[3], "2.0000,0.0000,2.0000,0.0000");
  EXPECT_EQ(rows[4], ",,3.0000,0.0000");
}

TEST(TopView, WithoutPosesItIsAnError) {
  ScratchFolder folder;
  EXPECT_FALSE(write_top_view(folder.path() / "top.png", {}, {}, "nothing"));
}

TEST(TrajectoryError, EachPoseCarriesItsTranslationErrorForThePalette) {
  ScratchFolder folder;
  ASSERT_TRUE(
      write_trajectory_error(folder.path() / "te.png", rising(vehicle_drive()), vehicle_drive(), "drive"));
  EXPECT_EQ(first_line(folder.path() / "te.csv"),
            "estimate_x_m,estimate_y_m,truth_x_m,truth_y_m,translation_error_m");
  const std::vector<std::string> rows = lines_of(folder.path() / "te.csv");
  ASSERT_EQ(rows.size(), 42u);
  EXPECT_EQ(rows[1], "0.0000,0.0000,0.0000,0.0000,0.00000");
  EXPECT_EQ(rows.back(), "20.0000,20.0000,20.0000,20.0000,4.00000");
  const std::string script = read_text(folder.path() / "te.gp");
  EXPECT_NE(script.find("lc palette"), std::string::npos) << script;
  EXPECT_NE(script.find("set cblabel 'error [m]'"), std::string::npos) << script;
}

TEST(ErrorTimeline, TumTimesAreSecondsSinceTheFirstPoseAndKittiHasFrames) {
  ScratchFolder folder;
  const Trajectory truth = vehicle_drive(), estimate = rising(truth);
  std::vector<std::int64_t> t_ns;
  for (std::size_t i = 0; i < truth.size(); ++i)
    t_ns.push_back(1'700'000'000'000'000'000 + 100'000'000 * static_cast<std::int64_t>(i));
  ASSERT_TRUE(write_error_timeline(folder.path() / "tum.png", estimate, truth, t_ns, "tum"));
  std::vector<std::string> rows = lines_of(folder.path() / "tum.csv");
  ASSERT_EQ(rows.size(), 42u);
  EXPECT_EQ(rows[0], "time_s,translation_error_m,rotation_error_deg");
  EXPECT_EQ(rows[2], "0.100000,0.10000,0.00000");
  EXPECT_NE(read_text(folder.path() / "tum.gp").find("set xlabel 'time [s]'"), std::string::npos);

  ASSERT_TRUE(write_error_timeline(folder.path() / "kitti.png", estimate, truth, {}, "kitti"));
  rows = lines_of(folder.path() / "kitti.csv");
  EXPECT_EQ(rows[0], "frame,translation_error_m,rotation_error_deg");
  EXPECT_EQ(rows.back(), "40,4.00000,0.00000");
  EXPECT_NE(read_text(folder.path() / "kitti.gp").find("set xlabel 'frame'"), std::string::npos);
}

TEST(SegmentPlot, ARunShorterThan100MetresTakesTenthsOfItsPathAndSaysSo) {
  ScratchFolder folder;
  const Trajectory truth = vehicle_drive();  // 40 m
  ASSERT_TRUE(write_segment_errors(folder.path() / "rpe.png", rising(truth), truth, 40.0, "drive"));
  const std::vector<std::string> rows = lines_of(folder.path() / "rpe.csv");
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows[0], "length_m,segments,translation_percent,rotation_deg_per_m");
  EXPECT_EQ(rows[1].substr(0, 5), "4.00,");
  EXPECT_EQ(rows[8].substr(0, 8), "32.00,1,");
  EXPECT_NE(read_text(folder.path() / "rpe.gp").find("10-80 % of the 40.0 m path"), std::string::npos);
}

TEST(SegmentPlot, ATruthThatDoesNotMoveHoldsNoSegmentAndIsAnError) {
  ScratchFolder folder;
  const Trajectory still(5, Eigen::Isometry3d::Identity());
  const auto status = write_segment_errors(folder.path() / "rpe.png", still, still, 0.0, "still");
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.find("rpe.png"), std::string::npos) << status.error().message;
}

TEST(EvalPlots, EachPngHasItsScriptsSize) {
  if (!gnuplot_on_path()) GTEST_SKIP() << kNoGnuplot;
  ScratchFolder folder;
  const Trajectory truth = vehicle_drive(), estimate = rising(truth);
  const auto status =
      write_eval_plots(folder.path() / "plots", estimate, truth, {}, evaluate(estimate, truth), "drive");
  ASSERT_TRUE(status) << status.error().message;
  EXPECT_EQ(png_size(folder.path() / "plots" / "top_view.png"), cv::Size(800, 800));
  EXPECT_EQ(png_size(folder.path() / "plots" / "trajectory_error.png"), cv::Size(900, 800));
  EXPECT_EQ(png_size(folder.path() / "plots" / "errors.png"), cv::Size(1000, 700));
  EXPECT_EQ(png_size(folder.path() / "plots" / "rpe_segments.png"), cv::Size(1000, 700));
}

}  // namespace
}  // namespace ravon::eval
