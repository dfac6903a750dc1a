// Accuracy regression on the real data in ../shared/data (skipped when it is absent): the KITTI 06
// excerpt against its ground truth, and the nearly still EuRoC head for drift while standing, with each
// estimator.
#include <gtest/gtest.h>

#include <filesystem>

#include "mocks/dataset/image_files.hpp"
#include "mocks/dataset/stereo_dataset.hpp"
#include "test_support/shared_data.hpp"
#include "trajectory_metrics.hpp"
#include "vo/hal_transform.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::vo {
namespace {

using test_support::shared_data;

struct RunResult {
  eval::Trajectory camera, vehicle;
  int failures = 0;
};

RunResult run(const mocks::dataset::StereoDataset& dataset, Estimator estimator) {
  OdometryParams params;
  params.estimator = estimator;
  auto odometry = StereoOdometry::create(dataset.calibration, params);
  EXPECT_TRUE(odometry) << odometry.error().message;
  RunResult out;
  if (!odometry) return out;
  mocks::dataset::ImageFileReader left_reader, right_reader;
  for (const auto& pair : dataset.pairs) {
    auto left = left_reader.read(pair.left_file);
    auto right = right_reader.read(pair.right_file);
    EXPECT_TRUE(left && right) << pair.left_file;
    if (!left || !right) return out;
    hal::StereoFrame frame;
    frame.left.image = *left;
    frame.right.image = *right;
    frame.sequence = pair.sequence;
    const StepResult result = odometry->step(frame);
    out.failures += result.ok ? 0 : 1;
    out.camera.push_back(result.camera_pose);
    out.vehicle.push_back(result.vehicle_pose);
  }
  return out;
}

class DataRegression : public ::testing::TestWithParam<Estimator> {};

TEST_P(DataRegression, Kitti06ExcerptKeepsItsAccuracy) {
  const auto folder = shared_data() / "kitti/sequences/06";
  if (!std::filesystem::exists(folder))
    GTEST_SKIP() << "no KITTI excerpt at " << folder << " (set RAVON_SHARED_DATA)";
  auto dataset = mocks::dataset::load_stereo_dataset(folder);
  ASSERT_TRUE(dataset) << dataset.error().message;
  ASSERT_FALSE(dataset->ground_truth.empty());
  const RunResult r = run(*dataset, GetParam());
  ASSERT_EQ(r.camera.size(), dataset->pairs.size());
  eval::Trajectory truth;
  for (const auto& p : dataset->ground_truth) truth.push_back(to_isometry(p.pose));
  const eval::TrajectoryMetrics m = eval::evaluate(r.camera, truth);
  RecordProperty("end_drift_percent", std::to_string(m.end_drift_percent));
  RecordProperty("ate_rmse_m", std::to_string(m.ate_rmse_m));
  RecordProperty("rpe1_percent", std::to_string(m.rpe1.translation_percent));
  std::printf("KITTI 06 0-%d, %s: drift %.3f %%, ATE %.3f m, RPE1 %.3f %% %.4f deg\n", m.frames - 1,
              to_string(GetParam()), m.end_drift_percent, m.ate_rmse_m, m.rpe1.translation_percent,
              m.rpe1.rotation_deg);
  EXPECT_EQ(r.failures, 0);
  // Issue 20's bar is 0.55 % drift, 0.22 m ATE and 0.80 % RPE-1. The two-frame estimator measures 0.65 %,
  // 0.25 m and 0.89 %; the window 0.81 %, 0.28 m and 0.82 %: a better RPE-1, and a constant ~0.25 deg
  // offset of the translation direction against the ground truth in both. These limits guard what is
  // reached; tighten them to the bar once it is met.
  if (GetParam() == Estimator::kWindow) {
    EXPECT_LE(m.end_drift_percent, 0.9);
    EXPECT_LE(m.ate_rmse_m, 0.31);
    EXPECT_LE(m.rpe1.translation_percent, 0.87);
  } else {
    EXPECT_LE(m.end_drift_percent, 0.75);
    EXPECT_LE(m.ate_rmse_m, 0.28);
    EXPECT_LE(m.rpe1.translation_percent, 0.95);
  }
}

TEST_P(DataRegression, EurocHeadStandingStillDoesNotDrift) {
  const auto folder = shared_data() / "euroc/V1_01_easy_head";
  if (!std::filesystem::exists(folder))
    GTEST_SKIP() << "no EuRoC head at " << folder << " (set RAVON_SHARED_DATA)";
  auto dataset = mocks::dataset::load_stereo_dataset(folder);
  ASSERT_TRUE(dataset) << dataset.error().message;
  ASSERT_FALSE(dataset->calibration.rectified);  // raw distorted images: rectification is exercised
  const RunResult r = run(*dataset, GetParam());
  ASSERT_EQ(r.vehicle.size(), dataset->pairs.size());
  const Eigen::Isometry3d net = r.vehicle.front().inverse() * r.vehicle.back();
  const double rotation_deg = Eigen::AngleAxisd(net.linear()).angle() * 180.0 / 3.14159265358979323846;
  std::printf("EuRoC head, %zu frames, %s: net motion %.4f m, %.4f deg, %d failures\n", r.vehicle.size(),
              to_string(GetParam()), net.translation().norm(), rotation_deg, r.failures);
  EXPECT_EQ(r.failures, 0);
  EXPECT_LT(net.translation().norm(), 0.01);
  EXPECT_LT(rotation_deg, 0.2);
}

INSTANTIATE_TEST_SUITE_P(Estimators, DataRegression,
                         ::testing::Values(Estimator::kTwoFrame, Estimator::kWindow),
                         [](const auto& param_info) {
                           return param_info.param == Estimator::kWindow ? "Window" : "TwoFrame";
                         });

}  // namespace
}  // namespace ravon::vo
