#include "mocks/dataset/opencv_stereo_calibration.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <string>

#include "temp_folder.hpp"

namespace ravon::mocks::dataset {
namespace {

// What a cv::stereoCalibrate user writes, produced with cv::FileStorage itself.
std::string opencv_calibration_text(bool with_k1 = true, double t_x = -0.12) {
  cv::FileStorage storage(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  storage << "image_width" << 640 << "image_height" << 480;
  if (with_k1) storage << "K1" << (cv::Mat_<double>(3, 3) << 500, 0, 320, 0, 501, 240, 0, 0, 1);
  storage << "D1" << (cv::Mat_<double>(1, 5) << -0.3, 0.1, 0.001, -0.002, 0.01);
  storage << "K2" << (cv::Mat_<double>(3, 3) << 502, 0, 318, 0, 503, 242, 0, 0, 1);
  storage << "D2" << (cv::Mat_<double>(1, 4) << -0.29, 0.09, 0.0, 0.0);
  const double c = std::cos(0.01);
  const double s = std::sin(0.01);
  storage << "R" << (cv::Mat_<double>(3, 3) << c, 0, s, 0, 1, 0, -s, 0, c);
  storage << "T" << (cv::Mat_<double>(3, 1) << t_x, 0.001, 0.002);
  return storage.releaseAndGetString();
}

TEST(OpenCvStereoCalibration, ReadsBothCamerasAndTheExtrinsics) {
  auto calibration = parse_opencv_stereo_calibration(opencv_calibration_text(), "stereo.yaml");
  ASSERT_TRUE(calibration) << calibration.error().message;
  EXPECT_EQ(calibration->left.width, 640);
  EXPECT_EQ(calibration->right.height, 480);
  EXPECT_DOUBLE_EQ(calibration->left.fy, 501);
  EXPECT_DOUBLE_EQ(calibration->right.cx, 318);
  EXPECT_DOUBLE_EQ(calibration->left.distortion[4], 0.01);
  EXPECT_DOUBLE_EQ(calibration->right.distortion[1], 0.09);
  EXPECT_EQ(calibration->left.model, hal::DistortionModel::kRadialTangential);
  EXPECT_DOUBLE_EQ(calibration->right_from_left.translation[0], -0.12);
  EXPECT_DOUBLE_EQ(calibration->right_from_left.rotation[2], std::sin(0.01));
  EXPECT_FALSE(calibration->rectified);
}

TEST(OpenCvStereoCalibration, WithoutIntrinsicsNamesTheKey) {
  auto calibration = parse_opencv_stereo_calibration(opencv_calibration_text(false), "stereo.yaml");
  ASSERT_FALSE(calibration);
  EXPECT_EQ(calibration.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_EQ(calibration.error().message, "stereo.yaml: K1: missing");
}

TEST(OpenCvStereoCalibration, NanAndGarbageAreErrors) {
  auto nan = parse_opencv_stereo_calibration(opencv_calibration_text(true, std::nan("")), "stereo.yaml");
  ASSERT_FALSE(nan);
  EXPECT_EQ(nan.error().message, "stereo.yaml: T: holds NaN or infinity");
  auto garbage = parse_opencv_stereo_calibration("{{{ not: [yaml", "stereo.yaml");
  ASSERT_FALSE(garbage);
  EXPECT_EQ(garbage.error().message.rfind("stereo.yaml: ", 0), 0u) << garbage.error().message;
  auto empty = parse_opencv_stereo_calibration("", "stereo.yaml");
  ASSERT_FALSE(empty);
}

TEST(OpenCvStereoCalibration, AMatrixSizeThatDoesNotFitItsDataIsRefusedBeforeReading) {
  std::string text = opencv_calibration_text();
  const std::size_t k1 = text.find("K1");
  text.replace(text.find("rows: 3", k1), 7, "rows: 100000000");
  auto calibration = parse_opencv_stereo_calibration(text, "stereo.yaml");
  ASSERT_FALSE(calibration);
  EXPECT_EQ(calibration.error().message,
            "stereo.yaml: K1: rows 100000000 x cols 3 does not fit its 9 values");
}

TEST(OpenCvStereoCalibration, LoadsFromAFile) {
  testing::TempFolder temp;
  testing::write_file(temp.path() / "stereo.yaml", opencv_calibration_text());
  auto calibration = load_opencv_stereo_calibration(temp.path() / "stereo.yaml");
  ASSERT_TRUE(calibration) << calibration.error().message;
  EXPECT_DOUBLE_EQ(calibration->left.fx, 500);
  auto missing = load_opencv_stereo_calibration(temp.path() / "absent.yaml");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, hal::ErrorCode::kIo);
}

}  // namespace
}  // namespace ravon::mocks::dataset
