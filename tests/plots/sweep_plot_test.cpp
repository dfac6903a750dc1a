// The sweep's plot: one panel per scenario and estimator with the modes it ran, drawn from a sweep.csv with
// several seeds per coverage as connected lines on a log axis.
#include "sweep_plot.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "plot_test_support.hpp"
#include "sweep_output.hpp"

namespace ravon::sweep {
namespace {

using eval::FilterMode;
using plots::testing::gnuplot_on_path;
using plots::testing::kNoGnuplot;
using plots::testing::ScratchFolder;

CellResult cell(mocks::sim::Scenario scenario, vo::Estimator estimator, std::uint64_t seed, double coverage,
                double drift_off, double drift_on, bool oracle) {
  CellResult c;
  c.options.scenario = scenario;
  c.options.estimator = estimator;
  c.options.seed = seed;
  c.options.coverage = coverage;
  c.off.end_drift_percent = drift_off;
  c.on.end_drift_percent = drift_on;
  if (oracle) {
    c.oracle = ModeResult{};
    c.oracle->end_drift_percent = drift_on / 2;
  }
  return c;
}

// Two panels, two seeds at each of three coverages; one drift of 0, which a log axis cannot show.
std::vector<CellResult> known_sweep() {
  std::vector<CellResult> cells;
  for (const std::uint64_t seed : {1, 2}) {
    for (const double coverage : {0.0, 0.25, 0.5}) {
      const double scale = 1.0 + 0.2 * static_cast<double>(seed);
      cells.push_back(cell(mocks::sim::Scenario::kTrack20, vo::Estimator::kTwoFrame, seed, coverage,
                           scale * (0.5 + 40 * coverage), coverage == 0.5 && seed == 1 ? 0.0 : 0.3 * scale,
                           true));
      cells.push_back(cell(mocks::sim::Scenario::kLoop, vo::Estimator::kWindow, seed, coverage,
                           scale * (0.4 + 20 * coverage), 0.2 * scale, false));
    }
  }
  return cells;
}

// Pixels of exactly this colour in the given columns: a line drawn across a panel has hundreds, points alone
// a few dozen.
int pixels_of(const cv::Mat& image, const cv::Vec3b& bgr, int first_column, int last_column) {
  int n = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = first_column; x < last_column; ++x) n += image.at<cv::Vec3b>(y, x) == bgr;
  }
  return n;
}

// sweep.csv of the known sweep, and its plot, in `folder`.
void plot_known_sweep(const ScratchFolder& folder) {
  const auto csv = folder.path() / "sweep.csv";
  const std::vector<CellResult> cells = known_sweep();
  ASSERT_TRUE(write_csv(csv.string(), cells));
  const auto status = write_plot(csv, sweep_panels(cells));
  ASSERT_TRUE(status) << status.error().message;
}

TEST(SweepPlot, APanelPerScenarioAndEstimatorWithTheModesItRan) {
  const std::vector<SweepPanel> panels = sweep_panels(known_sweep());
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(panels[0].scenario, "loop");
  EXPECT_EQ(panels[0].estimator, "window");
  EXPECT_EQ(panels[0].modes, (std::vector<FilterMode>{FilterMode::kOff, FilterMode::kOn}));
  EXPECT_EQ(panels[1].scenario, "track20");
  EXPECT_EQ(panels[1].estimator, "two-frame");
  EXPECT_EQ(panels[1].modes,
            (std::vector<FilterMode>{FilterMode::kOff, FilterMode::kOn, FilterMode::kOracle}));
}

TEST(SweepPlot, TheScriptReadsTheCsvOnALogAxisWithALinePerMode) {
  ScratchFolder folder;
  ASSERT_NO_FATAL_FAILURE(plot_known_sweep(folder));
  const std::string script = plots::testing::read_text(folder.path() / "sweep.gp");
  for (const char* line :
       {"'sweep.csv'", "set logscale y", "set output 'sweep.png'", "set multiplot layout 1,2",
        "set xlabel 'disturber coverage (target) [%]'", "title 'filter off'", "title 'filter on'",
        "title 'oracle'", "set title 'loop, window estimator'"}) {
    EXPECT_NE(script.find(line), std::string::npos) << line << " missing from\n" << script;
  }
}

TEST(SweepPlot, AKnownCsvDrawsAPngOfTwoPanelsWithConnectedLines) {
  if (!gnuplot_on_path()) GTEST_SKIP() << kNoGnuplot;
  ScratchFolder folder;
  ASSERT_NO_FATAL_FAILURE(plot_known_sweep(folder));
  const cv::Mat image = cv::imread((folder.path() / "sweep.png").string());
  ASSERT_EQ(image.size(), cv::Size(1280, 480));
  const cv::Vec3b off_colour(0x00, 0x5e, 0xd5), on_colour(0xb2, 0x72, 0x00), oracle_colour(0x73, 0x9e, 0x00);
  EXPECT_GT(pixels_of(image, off_colour, 0, 640), 300) << "no filter-off line in the loop panel";
  EXPECT_GT(pixels_of(image, on_colour, 640, 1280), 300) << "no filter-on line in the track20 panel";
  EXPECT_GT(pixels_of(image, oracle_colour, 640, 1280), 300) << "no oracle line in the track20 panel";
  EXPECT_LT(pixels_of(image, oracle_colour, 0, 640), 100)
      << "an oracle line in the loop panel, which ran none";
}

TEST(SweepPlot, PanelsFillRowsOfTwo) {
  ScratchFolder folder;
  const auto csv = folder.path() / "sweep.csv";
  ASSERT_TRUE(write_csv(csv.string(), known_sweep()));
  for (const auto& [count, size] :
       {std::pair{1, "size 640,480"}, {2, "size 1280,480"}, {3, "size 1280,960"}}) {
    const std::vector<SweepPanel> panels(static_cast<std::size_t>(count),
                                         {"loop", "window", {FilterMode::kOff}});
    const auto status = write_plot(csv, panels);
    ASSERT_TRUE(status) << status.error().message;
    EXPECT_NE(plots::testing::read_text(folder.path() / "sweep.gp").find(size), std::string::npos)
        << count << " panels";
  }
}

TEST(SweepPlot, NoPanelIsAnError) {
  ScratchFolder folder;
  EXPECT_FALSE(write_plot(folder.path() / "sweep.csv", {}));
}

}  // namespace
}  // namespace ravon::sweep
