// ravon-eval: compares a trajectory with ground truth (RPE over 1 and 10 frames, ATE, end-point drift,
// the KITTI segment metric) and draws plots of the errors with gnuplot.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "eval_plots.hpp"
#include "metrics_report.hpp"
#include "plots/gnuplot.hpp"
#include "trajectory_io.hpp"

int main(int argc, char** argv) {
  using namespace ravon::eval;
  CLI::App app{
      "Compare an estimated trajectory with ground truth. Both files are TUM (t x y z qx qy qz qw; paired by "
      "time) or KITTI (3x4 row-major per line; paired by line). Both are re-anchored to start at the "
      "identity."};
  std::string estimate_file, truth_file, plot_dir;
  double max_dt_s = 0.02;
  app.add_option("--estimate", estimate_file, "estimated trajectory")->required()->check(CLI::ExistingFile);
  app.add_option("--truth", truth_file, "ground-truth trajectory")->required()->check(CLI::ExistingFile);
  app.add_option(
      "--plot", plot_dir,
      "folder for the plots, drawn by gnuplot, each as PNG with its CSV and gnuplot script: "
      "top_view (estimate and ground truth from above), trajectory_error (the estimate coloured by "
      "its translation error), errors (translation and rotation error over time) and "
      "rpe_segments (the relative pose error per segment length)");
  app.add_option("--max-dt", max_dt_s, "TUM pairing: largest time difference in seconds")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  auto estimate = read_trajectory(estimate_file);
  if (!estimate) {
    std::fprintf(stderr, "ravon-eval: %s\n", estimate.error().message.c_str());
    return 1;
  }
  auto truth = read_trajectory(truth_file);
  if (!truth) {
    std::fprintf(stderr, "ravon-eval: %s\n", truth.error().message.c_str());
    return 1;
  }
  Trajectory est, gt;
  std::vector<std::int64_t> t_ns;  // the pairs' times; empty for KITTI files
  if (!estimate->t_ns.empty() && !truth->t_ns.empty()) {
    associate(*estimate, *truth, static_cast<std::int64_t>(max_dt_s * 1e9), est, gt, t_ns);
  } else if (estimate->t_ns.empty() && truth->t_ns.empty()) {
    est = estimate->poses;
    gt = truth->poses;
  } else {
    std::fprintf(stderr, "ravon-eval: one file is TUM and the other KITTI; give both in the same format\n");
    return 1;
  }
  if (est.size() < 2 || gt.size() < 2) {
    std::fprintf(stderr, "ravon-eval: fewer than two poses pair up between %s and %s\n",
                 estimate_file.c_str(), truth_file.c_str());
    return 1;
  }
  const TrajectoryMetrics metrics = evaluate(est, gt);
  std::printf("%s", format_metrics(metrics).c_str());
  if (!plot_dir.empty()) {
    if (auto ok = write_eval_plots(plot_dir, est, gt, t_ns, metrics, estimate_file); !ok) {
      std::fprintf(stderr, "ravon-eval: %s\n", ok.error().message.c_str());
      return 1;
    }
    if (ravon::plots::gnuplot_missing()) {
      std::printf("plot data and gnuplot scripts written to %s (no PNG: gnuplot is not on PATH)\n",
                  plot_dir.c_str());
    } else {
      std::printf("plots written to %s\n", plot_dir.c_str());
    }
  }
  return 0;
}
