#pragma once
// The KITTI filter sweep's table (printed and as CSV), the bar of issue 9, and the derived odometry as CSV.
// Every output says that the wheel odometry is derived from the ground truth.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "hal/result.hpp"
#include "kitti_run.hpp"

namespace ravon::kitti_filter {

// One line naming the derivation and each error size, for every report.
std::string describe_odometry(const DerivedOdometry& odometry);

void print_table(std::ostream& out, const KittiFilterRun& run, const std::vector<CellResult>& cells);
hal::Status write_csv(const std::string& path, const KittiFilterRun& run,
                      const std::vector<CellResult>& cells);
// One row per VO step of each mode and coverage.
hal::Status write_frame_log(const std::string& path, const std::vector<CellResult>& cells);
// One row per frame pair: the derived delta and its covariance.
hal::Status write_odometry_csv(const std::string& path, const KittiFilterRun& run);

// Issue 9's bar on real images: filter on at 25 % pasted coverage within 1.5 x its own 0 % end-point drift.
struct Bar {
  double clean_drift_percent = 0;
  double drift_percent = 0;
  double ratio() const { return clean_drift_percent > 0 ? drift_percent / clean_drift_percent : 0; }
  bool met() const { return drift_percent <= 1.5 * clean_drift_percent; }
};
// From the cells of `estimator`.
std::optional<Bar> bar(const std::vector<CellResult>& cells,
                       vo::Estimator estimator = vo::Estimator::kTwoFrame);

}  // namespace ravon::kitti_filter
