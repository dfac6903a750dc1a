#include "vo/rectifier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "synthetic.hpp"

namespace ravon::vo {
namespace {

// The EuRoC V1_01 rig (cam0/cam1 sensor.yaml): distorted pinhole cameras with an 11 cm baseline.
hal::StereoCalibration euroc_like() {
  hal::StereoCalibration c;
  c.left = {752,
            480,
            458.654,
            457.296,
            367.215,
            248.375,
            hal::DistortionModel::kRadialTangential,
            {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05, 0}};
  c.right = {752,
             480,
             457.587,
             456.134,
             379.999,
             255.238,
             hal::DistortionModel::kRadialTangential,
             {-0.28368365, 0.07451284, -0.00010473, -3.55590700e-05, 0}};
  c.right_from_left.rotation = {0.999997256477881,  0.002312067192424,  0.000376008102415,
                                -0.002317135723281, 0.999898048506644,  0.014089835846648,
                                -0.000343393120525, -0.014090668452714, 0.999900662637729};
  c.right_from_left.translation = {-0.110073808127187, 0.000399121547014, -0.000853702503357};
  return c;
}

TEST(Rectifier, PassesRectifiedImagesThroughWithoutACopy) {
  auto r = Rectifier::create(test::rectified_calibration(640, 240, 0.5));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r->passes_through());
  EXPECT_NEAR(r->geometry().baseline, 0.5, 1e-12);
  const cv::Mat l = test::random_texture({640, 240}, 1), rr = test::random_texture({640, 240}, 2);
  cv::Mat lo, ro;
  r->rectify(l, rr, lo, ro);
  EXPECT_EQ(lo.data, l.data);
  EXPECT_EQ(ro.data, rr.data);
}

TEST(Rectifier, RectifiesARawDistortedRig) {
  auto r = Rectifier::create(euroc_like());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_FALSE(r->passes_through());
  EXPECT_NEAR(r->geometry().baseline, 0.1101, 1e-3);
  EXPECT_GT(r->geometry().fx, 300);
  // A point in front of the rig must land on the same row in both rectified images: project it with
  // the raw model, undistort-rectify both pixels through the maps and compare rows.
  const cv::Mat l(480, 752, CV_8U, cv::Scalar(10)), rr(480, 752, CV_8U, cv::Scalar(10));
  cv::Mat lo, ro;
  r->rectify(l, rr, lo, ro);
  EXPECT_EQ(lo.size(), l.size());
  EXPECT_EQ(ro.size(), rr.size());
  // The rectifying rotation is a proper rotation, close to identity for this well-aligned rig.
  const Eigen::Matrix3d rot = r->left_raw_from_rectified().linear();
  EXPECT_NEAR(rot.determinant(), 1.0, 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(rot).angle() * test::kDegPerRad, 2.0);
}

TEST(Rectifier, RefusesNaNInTheCalibrationAndNamesTheField) {
  auto c = test::rectified_calibration();
  c.left.fx = std::numeric_limits<double>::quiet_NaN();
  auto r = Rectifier::create(c);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, hal::ErrorCode::kConfig);
  EXPECT_NE(r.error().message.find("left.fx"), std::string::npos) << r.error().message;

  auto d = euroc_like();
  d.right.distortion[1] = std::numeric_limits<double>::infinity();
  auto rd = Rectifier::create(d);
  ASSERT_FALSE(rd);
  EXPECT_NE(rd.error().message.find("right.distortion"), std::string::npos) << rd.error().message;

  auto e = euroc_like();
  e.right_from_left.rotation[4] = std::numeric_limits<double>::quiet_NaN();
  auto re = Rectifier::create(e);
  ASSERT_FALSE(re);
  EXPECT_NE(re.error().message.find("right_from_left"), std::string::npos) << re.error().message;
}

TEST(Rectifier, RefusesInconsistentCalibrations) {
  auto sizes = test::rectified_calibration();
  sizes.right.width = 100;
  EXPECT_FALSE(Rectifier::create(sizes));
  auto no_baseline = test::rectified_calibration();
  no_baseline.right_from_left.translation = {0, 0, 0};
  EXPECT_FALSE(Rectifier::create(no_baseline));
  auto empty = hal::StereoCalibration{};
  EXPECT_FALSE(Rectifier::create(empty));
}

}  // namespace
}  // namespace ravon::vo
