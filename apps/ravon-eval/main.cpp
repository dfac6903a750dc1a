// ravon-eval: compares a trajectory with ground truth (RPE over 1 and 10 frames, ATE, end-point drift,
// the KITTI segment metric) and draws a top view as PNG.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "metrics_report.hpp"
#include "top_view_plot.hpp"
#include "trajectory_io.hpp"

int main(int argc, char** argv) {
  using namespace ravon::eval;
  CLI::App app{
      "Compare an estimated trajectory with ground truth. Both files are TUM (t x y z qx qy qz qw; paired by "
      "time) or KITTI (3x4 row-major per line; paired by line). Both are re-anchored to start at the "
      "identity."};
  std::string estimate_file, truth_file, plot_file;
  double max_dt_s = 0.02;
  app.add_option("--estimate", estimate_file, "estimated trajectory")->required()->check(CLI::ExistingFile);
  app.add_option("--truth", truth_file, "ground-truth trajectory")->required()->check(CLI::ExistingFile);
  app.add_option("--plot", plot_file, "write a top view (estimate against ground truth) to this PNG");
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
  if (!estimate->t_ns.empty() && !truth->t_ns.empty()) {
    associate(*estimate, *truth, static_cast<std::int64_t>(max_dt_s * 1e9), est, gt);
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
  if (!plot_file.empty()) {
    if (auto ok = write_top_view(plot_file, est, gt, estimate_file); !ok) {
      std::fprintf(stderr, "ravon-eval: %s\n", ok.error().message.c_str());
      return 1;
    }
    std::printf("top view written to %s\n", plot_file.c_str());
  }
  return 0;
}
