#include "vo/stereo_odometry.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <opencv2/imgproc.hpp>

#include "synthetic.hpp"

namespace ravon::vo {
namespace {

class StereoOdometryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    calibration_ = test::rectified_calibration();
    geometry_ = test::geometry_of(calibration_);
    scene_.far_texture = test::random_texture({geometry_.width, geometry_.height}, 21);
    scene_.near_texture = test::random_texture({geometry_.width, geometry_.height}, 22);
  }
  StereoOdometry make() {
    auto vo = StereoOdometry::create(calibration_);
    EXPECT_TRUE(vo) << vo.error().message;
    return std::move(*vo);
  }
  hal::StereoCalibration calibration_;
  StereoGeometry geometry_;
  test::PlaneScene scene_;
};

TEST_F(StereoOdometryTest, FollowsASidewaysMotionOfAKnownScene) {
  StereoOdometry vo = make();
  const double step_m = 0.05;
  cv::Mat left, right;
  StepResult last;
  for (int i = 0; i < 8; ++i) {
    test::render(scene_, geometry_, i * step_m, left, right);
    last = vo.step(left, right, static_cast<std::uint64_t>(i));
    ASSERT_TRUE(last.ok) << i << ": " << to_string(last.failure);
  }
  const FrameReport& report = vo.report();
  EXPECT_GT(report.inliers, 50);
  EXPECT_EQ(report.hypotheses_scored, OdometryParams{}.ransac.hypotheses);
  EXPECT_EQ(report.tracks.size(), static_cast<std::size_t>(report.features));
  // The camera moved +x: 7 steps of 5 cm, no rotation.
  EXPECT_NEAR(last.camera_pose.translation().x(), 7 * step_m, 0.01);
  EXPECT_NEAR(last.camera_pose.translation().y(), 0.0, 0.01);
  EXPECT_NEAR(last.camera_pose.translation().z(), 0.0, 0.02);
  EXPECT_LT(Eigen::AngleAxisd(last.camera_pose.linear()).angle() * test::kDegPerRad, 0.2);
  EXPECT_NEAR(last.camera_delta.translation().x(), -step_m, 0.01);  // points move -x in the camera
}

TEST_F(StereoOdometryTest, AStandingCameraDoesNotDrift) {
  StereoOdometry vo = make();
  cv::Mat left, right;
  test::render(scene_, geometry_, 0.0, left, right);
  cv::RNG rng(3);
  StepResult last;
  int keyframes = 0;
  for (int i = 0; i < 30; ++i) {
    cv::Mat noise(left.size(), CV_16S), l, r;
    rng.fill(noise, cv::RNG::NORMAL, 0, 2);
    cv::add(left, noise, l, cv::noArray(), CV_8U);
    rng.fill(noise, cv::RNG::NORMAL, 0, 2);
    cv::add(right, noise, r, cv::noArray(), CV_8U);
    last = vo.step(l, r, static_cast<std::uint64_t>(i));
    ASSERT_TRUE(last.ok) << i << ": " << to_string(last.failure);
    keyframes += vo.report().new_keyframe ? 1 : 0;
  }
  EXPECT_EQ(keyframes, 1);  // the reference frame is kept throughout
  EXPECT_LT(last.camera_pose.translation().norm(), 0.005);
}

TEST_F(StereoOdometryTest, ReportsBadInputInsteadOfCrashing) {
  StereoOdometry vo = make();
  cv::Mat left, right;
  test::render(scene_, geometry_, 0.0, left, right);
  EXPECT_EQ(vo.step(cv::Mat(), right, 0).failure, FailureReason::kEmptyImage);
  EXPECT_EQ(vo.step(left, cv::Mat(), 0).failure, FailureReason::kEmptyImage);
  EXPECT_EQ(vo.step(left, right(cv::Rect(0, 0, 100, 100)), 0).failure, FailureReason::kSizeMismatch);
  cv::Mat small_left, small_right;
  cv::resize(left, small_left, {320, 120});
  cv::resize(right, small_right, {320, 120});
  EXPECT_EQ(vo.step(small_left, small_right, 0).failure, FailureReason::kSizeMismatch);
  cv::Mat colour;
  cv::cvtColor(left, colour, cv::COLOR_GRAY2BGR);
  EXPECT_EQ(vo.step(colour, colour, 0).failure, FailureReason::kUnsupportedFormat);
  const cv::Mat black(left.size(), CV_8U, cv::Scalar(0)), white(left.size(), CV_8U, cv::Scalar(255));
  EXPECT_EQ(vo.step(black, black, 0).failure, FailureReason::kBlankImage);
  EXPECT_EQ(vo.step(left, white, 0).failure, FailureReason::kBlankImage);

  const StepResult first = vo.step(left, right, 1);
  ASSERT_TRUE(first.ok);
  const StepResult same = vo.step(left.clone(), right.clone(), 2);
  EXPECT_FALSE(same.ok);
  EXPECT_EQ(same.failure, FailureReason::kIdenticalFrames);
  EXPECT_TRUE(same.camera_pose.isApprox(first.camera_pose));  // the pose is held
  EXPECT_FALSE(vo.report().ok);
}

TEST_F(StereoOdometryTest, AnUnrelatedFrameFailsWithTooFewInliersAndHoldsThePose) {
  StereoOdometry vo = make();
  cv::Mat left, right;
  test::render(scene_, geometry_, 0.0, left, right);
  ASSERT_TRUE(vo.step(left, right, 0).ok);
  test::PlaneScene other;
  other.far_texture = test::random_texture(left.size(), 91);
  other.near_texture = test::random_texture(left.size(), 92);
  cv::Mat l2, r2;
  test::render(other, geometry_, 0.0, l2, r2);
  const StepResult failed = vo.step(l2, r2, 1);
  EXPECT_FALSE(failed.ok);
  EXPECT_TRUE(failed.failure == FailureReason::kTooFewInliers ||
              failed.failure == FailureReason::kTooFewFeatures)
      << to_string(failed.failure);
  EXPECT_TRUE(failed.camera_pose.isApprox(Eigen::Isometry3d::Identity()));
  // It restarts from the unrelated frame and tracks on from there.
  cv::Mat l3, r3;
  test::render(other, geometry_, 0.05, l3, r3);
  const StepResult resumed = vo.step(l3, r3, 2);
  EXPECT_TRUE(resumed.ok) << to_string(resumed.failure);
}

TEST_F(StereoOdometryTest, RefusesACalibrationWithNaN) {
  auto c = calibration_;
  c.right.cy = std::numeric_limits<double>::quiet_NaN();
  auto vo = StereoOdometry::create(c);
  ASSERT_FALSE(vo);
  EXPECT_EQ(vo.error().code, hal::ErrorCode::kConfig);
  EXPECT_NE(vo.error().message.find("right.fx/fy/cx/cy"), std::string::npos) << vo.error().message;
}

// Drops every other track, as the odometry-predicted filter will drop wrong flow.
class EveryOtherTrack : public TrackFilter {
 public:
  void classify(std::span<const Correspondence> correspondences, const MotionPrior&, const StereoGeometry&,
                std::span<TrackClass> verdicts) override {
    for (std::size_t i = 0; i < correspondences.size(); ++i) {
      verdicts[i] = i % 2 == 0 ? TrackClass::kWrongFlow : TrackClass::kConsistent;
    }
    ++calls;
  }
  int calls = 0;
};

TEST_F(StereoOdometryTest, ATrackFilterDropsTracksBeforeEstimationWhenAPriorIsGiven) {
  StereoOdometry vo = make();
  EveryOtherTrack filter;
  vo.set_track_filter(&filter);
  cv::Mat left, right;
  test::render(scene_, geometry_, 0.0, left, right);
  ASSERT_TRUE(vo.step(left, right, 0).ok);
  test::render(scene_, geometry_, 0.05, left, right);
  MotionPrior prior;
  prior.camera_delta.translation() = Eigen::Vector3d(-0.05, 0, 0);
  const StepResult result = vo.step(left, right, 1, &prior);
  ASSERT_TRUE(result.ok) << to_string(result.failure);
  EXPECT_EQ(filter.calls, 1);
  int filtered = 0, consistent = 0;
  for (const TrackReport& t : vo.report().tracks) {
    filtered += t.status == TrackStatus::kFiltered ? 1 : 0;
    consistent += t.classification == TrackClass::kConsistent ? 1 : 0;
    if (t.status == TrackStatus::kFiltered) {
      EXPECT_EQ(t.classification, TrackClass::kWrongFlow);
    }
  }
  EXPECT_GT(filtered, 20);
  EXPECT_LE(vo.report().inliers, consistent);
  EXPECT_NEAR(result.camera_pose.translation().x(), 0.05, 0.01);
  // Without a prior the filter is not asked.
  test::render(scene_, geometry_, 0.10, left, right);
  ASSERT_TRUE(vo.step(left, right, 2).ok);
  EXPECT_EQ(filter.calls, 1);
}

}  // namespace
}  // namespace ravon::vo
