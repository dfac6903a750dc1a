// The live view's parts without a window: the top view's projection, its drawing, the status line and the
// keys.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "live_controls.hpp"
#include "live_top_view.hpp"
#include "repaint_limit.hpp"
#include "status_text.hpp"

namespace ravon::apps {
namespace {

Eigen::Isometry3d at(double x, double y, double yaw = 0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() << x, y, 0;
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

TEST(TopViewProjection, MapsTheBoxOntoThePanelAtOneScaleWithTheVerticalAxisUp) {
  // 10 m into 200 px (220 less two margins of 10): 20 px/m, the box's centre in the panel's.
  const TopViewProjection projection({0, 0}, {10, 10}, 220, 10, 1);
  EXPECT_DOUBLE_EQ(projection.pixels_per_metre(), 20);
  EXPECT_EQ(projection.pixel({5, 5}), cv::Point(110, 110));
  EXPECT_EQ(projection.pixel({0, 0}), cv::Point(10, 210));
  EXPECT_EQ(projection.pixel({10, 10}), cv::Point(210, 10));
  EXPECT_EQ(projection.pixel({7.5, 5}), cv::Point(160, 110));
}

TEST(TopViewProjection, ASmallBoxGrowsToTheMinimumSpanAboutItsCentre) {
  const TopViewProjection projection({2, -1}, {4, 1}, 220, 10, 10);
  EXPECT_DOUBLE_EQ(projection.pixels_per_metre(), 20);
  EXPECT_EQ(projection.pixel({3, 0}), cv::Point(110, 110));
  EXPECT_EQ(projection.pixel({8, 0}), cv::Point(210, 110));
}

int pixels_of(const cv::Mat& image, const cv::Scalar& colour) {
  int count = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      if (p[0] == colour[0] && p[1] == colour[1] && p[2] == colour[2]) ++count;
    }
  }
  return count;
}

TEST(LiveTopView, DrawsTheFusedPathWhereTheProjectionPutsItsPoses) {
  const TopViewStyle style;
  LiveTopView view(LiveTopViewAxes{}, 400, style);
  for (int i = 0; i <= 40; ++i) view.add(at(0.5 * i, 0), at(0.5 * i, 1.0), std::nullopt);
  cv::Mat panel;
  view.draw(panel);
  ASSERT_EQ(panel.size(), cv::Size(400, 400));
  // The path runs along x: at its middle, the fused colour is on the path's pixel and not a metre off it.
  const cv::Point middle = view.pixel_of(at(10, 0));
  EXPECT_EQ(panel.at<cv::Vec3b>(middle), cv::Vec3b(0, 0, 230));
  const cv::Point wheels = view.pixel_of(at(10, 1.0));
  EXPECT_LT(wheels.y, middle.y) << "y (left) is up the panel";
  EXPECT_EQ(panel.at<cv::Vec3b>(wheels), cv::Vec3b(0, 140, 255));
  EXPECT_GT(pixels_of(panel, style.field_of_view), 100) << "the camera's field of view ahead of the vehicle";
}

TEST(LiveTopView, TheTruthStartsWhereTheEstimateStarted) {
  const TopViewStyle style;
  LiveTopView view(LiveTopViewAxes{}, 400, style);
  // A dataset's truth is in its own world; the estimate starts at the identity.
  for (int i = 0; i <= 20; ++i) view.add(at(0.5 * i, 0), std::nullopt, at(100, 50 + 0.5 * i, M_PI / 2));
  cv::Mat panel;
  view.draw(panel);
  // Unanchored, the view would span the 100 m between the two and shrink the 10 m driven to a few pixels.
  EXPECT_GT(view.pixel_of(at(10, 0)).x - view.pixel_of(at(0, 0)).x, 150);
  EXPECT_EQ(panel.at<cv::Vec3b>(view.pixel_of(at(5, 0))), cv::Vec3b(0, 0, 230));
}

TEST(LiveTopView, TheFieldOfViewLiesAlongTheCamerasAxis) {
  const TopViewStyle style;
  LiveTopViewAxes axes;
  axes.optical = Eigen::Vector3d::UnitY();  // a camera looking left
  axes.horizontal_fov_rad = 0.5;
  LiveTopView view(axes, 400, style);
  view.add(at(0, 0), std::nullopt, std::nullopt);
  cv::Mat panel;
  view.draw(panel);
  const cv::Point left = view.pixel_of(at(0, 4)), right = view.pixel_of(at(0, -4));
  EXPECT_EQ(panel.at<cv::Vec3b>(left), cv::Vec3b(255, 200, 170));
  EXPECT_NE(panel.at<cv::Vec3b>(right), cv::Vec3b(255, 200, 170));
}

PoseRecord known_record() {
  PoseRecord record;
  record.index = 123;
  record.vo_ok = true;
  record.report.tracked = 300;
  record.wrong_flow = 40;
  record.report.inliers = 210;
  record.ingest_to_pose_ns = 23'400'000;
  record.odometry.reason = odometry_input::NoPrior::kNone;
  return record;
}

TEST(StatusText, SaysTheFramesCountsRateAndLatency) {
  const auto lines = status_text(known_record(), {14.96, vo::Estimator::kTwoFrame, "synced", false});
  EXPECT_EQ(lines[0], "frame 123  15.0 fps  tracks kept 260 rejected 40  inliers 210  latency 23.4 ms");
  EXPECT_EQ(lines[1], "two-frame  |  odometry ok  |  ntp synced");
}

TEST(StatusText, SaysTheWindowsStateAndWhatWentWrong) {
  PoseRecord record = known_record();
  record.report.window.active = true;
  record.report.window.frames = 8;
  record.report.window.landmarks = 412;
  record.report.prior_distrusted = true;
  record.clock_step = true;
  auto lines = status_text(record, {10, vo::Estimator::kWindow, "", true});
  EXPECT_EQ(lines[1],
            "window 8 frames, 412 tracks  |  odometry distrusted  |  time: no ntp check, CLOCK STEP");
  EXPECT_NE(lines[0].find("PAUSED"), std::string::npos);

  record.odometry.reason = odometry_input::NoPrior::kNoOdometry;
  record.camera_lost = true;
  lines = status_text(record, {10, vo::Estimator::kTwoFrame, "", false});
  EXPECT_EQ(lines[1].rfind("two-frame, CAMERA LOST  |  odometry none (", 0), 0u) << lines[1];
  EXPECT_NE(lines[1].find("): vision only"), std::string::npos) << lines[1];
}

TEST(FrameRate, AveragesThePeriodBetweenPoses) {
  FrameRate rate;
  EXPECT_EQ(rate.add(1'000'000'000), 0);
  double fps = 0;
  for (int i = 1; i <= 50; ++i) fps = rate.add(1'000'000'000 + i * 50'000'000LL);
  EXPECT_NEAR(fps, 20, 1e-6);
}

TEST(RepaintLimit, PaintsTheFirstFrameThenAtMostThirtyTimesASecond) {
  RepaintLimit limit;
  const std::int64_t t0 = 5'000'000'000;
  EXPECT_TRUE(limit.due(t0));
  EXPECT_FALSE(limit.due(t0 + 20'000'000)) << "a source at 50 Hz";
  EXPECT_TRUE(limit.due(t0 + 40'000'000));
  // A 10 Hz camera: every frame.
  for (int i = 1; i <= 10; ++i) EXPECT_TRUE(limit.due(t0 + 40'000'000 + i * 100'000'000LL));
}

TEST(LiveControls, SpacePausesAndResumes) {
  LiveControls controls;
  EXPECT_FALSE(controls.hold());
  controls.on_key(LiveControls::kPause);
  EXPECT_TRUE(controls.paused());
  EXPECT_TRUE(controls.hold());
  controls.on_key(-1);
  EXPECT_TRUE(controls.hold());
  controls.on_key(LiveControls::kPause | 0x100000);  // with a modifier bit, as highgui reports some keys
  EXPECT_FALSE(controls.hold());
}

TEST(LiveControls, NStepsOneFrameAndStaysPaused) {
  LiveControls controls;
  controls.on_key(LiveControls::kStep);
  EXPECT_FALSE(controls.hold()) << "the step's frame goes through";
  EXPECT_TRUE(controls.hold()) << "then it waits again";
  controls.on_key(LiveControls::kStep);
  controls.on_key(LiveControls::kStep);
  EXPECT_FALSE(controls.hold());
  EXPECT_FALSE(controls.hold());
  EXPECT_TRUE(controls.hold());
}

TEST(LiveControls, SAsksForOneSnapshot) {
  LiveControls controls;
  EXPECT_FALSE(controls.take_snapshot());
  controls.on_key(LiveControls::kSnapshot);
  EXPECT_TRUE(controls.take_snapshot());
  EXPECT_FALSE(controls.take_snapshot());
  EXPECT_FALSE(controls.paused());
}

}  // namespace
}  // namespace ravon::apps
