#include "mocks/dataset/kitti.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "mocks/dataset/playback_stereo_camera.hpp"
#include "temp_folder.hpp"

namespace ravon::mocks::dataset {
namespace {

namespace fs = std::filesystem;
using testing::TempFolder;
using testing::test_image;
using testing::write_file;
using testing::write_png;

constexpr std::string_view kCalib =
    "P0: 700 0 300 0 0 700 100 0 0 0 1 0\n"
    "P1: 700 0 300 -350 0 700 100 0 0 0 1 0\n"
    "P2: 700 0 300 40 0 700 100 0.2 0 0 1 0.003\n"
    "P3: 700 0 300 -300 0 700 100 0.1 0 0 1 0.003\n"
    "Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n";

constexpr int kWidth = 40;
constexpr int kHeight = 30;
constexpr int kFrames = 3;

// <temp>/sequences/00 with three pairs, calib.txt, times.txt and <temp>/poses/00.txt.
fs::path make_sequence(const fs::path& root) {
  const fs::path sequence = root / "sequences" / "00";
  std::string times;
  std::string poses;
  for (int i = 0; i < kFrames; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", i);
    write_png(sequence / "image_0" / name, test_image(kWidth, kHeight, i));
    write_png(sequence / "image_1" / name, test_image(kWidth, kHeight, 100 + i));
    times += std::to_string(i) + ".1\n";
    poses += "1 0 0 0 0 1 0 0 0 0 1 " + std::to_string(i * 2) + "\n";
  }
  write_file(sequence / "calib.txt", kCalib);
  write_file(sequence / "times.txt", times);
  write_file(root / "poses" / "00.txt", poses);
  return sequence;
}

TEST(KittiCalib, ReadsBaselineAndIntrinsicsFromP0AndP1) {
  auto projections = parse_kitti_calib(kCalib, "calib.txt");
  ASSERT_TRUE(projections) << projections.error().message;
  auto calibration = kitti_stereo_calibration(*projections, kWidth, kHeight, "calib.txt");
  ASSERT_TRUE(calibration) << calibration.error().message;
  EXPECT_TRUE(calibration->rectified);
  EXPECT_DOUBLE_EQ(calibration->left.fx, 700);
  EXPECT_DOUBLE_EQ(calibration->right.cy, 100);
  EXPECT_DOUBLE_EQ(calibration->right_from_left.translation[0], -350.0 / 700.0);
  EXPECT_EQ(calibration->left.width, kWidth);
  EXPECT_EQ(calibration->left.model, hal::DistortionModel::kNone);
}

TEST(KittiCalib, WrongNumberOfValuesNamesFileLineAndKey) {
  auto result = parse_kitti_calib("P0: 700 0 300 0 0 700 100 0 0 0 1 0\nP1: 700 0 300 -350 0 700\n", "c.txt");
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_EQ(result.error().message, "c.txt:2: P1: expected 12 numbers, found 6");
}

TEST(KittiCalib, NonNumberIsRejected) {
  auto result = parse_kitti_calib(
      "P0: 700 0 300 0 0 700 1O0 0 0 0 1 0\nP1: 700 0 300 -350 0 700 100 0 0 0 1 0\n", "c.txt");
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().message, "c.txt:1: P0 value 7: '1O0' is not a number");
}

TEST(KittiCalib, NanIsRejected) {
  auto result = parse_kitti_calib(
      "P0: 700 0 300 0 0 700 100 0 0 0 1 0\nP1: 700 0 nan -350 0 700 100 0 0 0 1 0\n", "c.txt");
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("c.txt:2: P1 value 3: 'nan' is not finite"), std::string::npos)
      << result.error().message;
}

TEST(KittiCalib, MissingRightCameraAndLineWithoutKeyAreErrors) {
  auto missing = parse_kitti_calib("P0: 700 0 300 0 0 700 100 0 0 0 1 0\n", "c.txt");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("missing P1:"), std::string::npos);
  auto no_key = parse_kitti_calib("700 0 300 0 0 700 100 0 0 0 1 0\n", "c.txt");
  ASSERT_FALSE(no_key);
  EXPECT_NE(no_key.error().message.find("c.txt:1: expected 'NAME: numbers'"), std::string::npos);
}

TEST(KittiCalib, RightCameraOnTheLeftIsRefused) {
  auto projections = parse_kitti_calib(
      "P0: 700 0 300 0 0 700 100 0 0 0 1 0\nP1: 700 0 300 350 0 700 100 0 0 0 1 0\n", "c.txt");
  ASSERT_TRUE(projections);
  auto calibration = kitti_stereo_calibration(*projections, kWidth, kHeight, "c.txt");
  ASSERT_FALSE(calibration);
  EXPECT_NE(calibration.error().message.find("not positive"), std::string::npos);
}

TEST(KittiTimes, ParsesScientificNotationAndRefusesGoingBack) {
  auto times = parse_kitti_times("0.000000e+00\n1.000000e-01\n2.000000e-01\n", "times.txt");
  ASSERT_TRUE(times) << times.error().message;
  EXPECT_EQ(*times, (std::vector<std::int64_t>{0, 100'000'000, 200'000'000}));
  auto backwards = parse_kitti_times("0.2\n0.1\n", "times.txt");
  ASSERT_FALSE(backwards);
  EXPECT_EQ(backwards.error().message, "times.txt:2: time '0.1' goes backwards");
}

TEST(KittiPoses, RefusesAMatrixThatIsNotARotation) {
  auto poses = parse_kitti_poses("1 0 0 0 0 1 0 0 0 0 1 0\n2 0 0 0 0 1 0 0 0 0 1 0\n", "00.txt");
  ASSERT_FALSE(poses);
  EXPECT_NE(poses.error().message.find("00.txt:2: pose: the rotation is not orthonormal"), std::string::npos);
}

TEST(KittiSequence, LoadsPairsStampsCalibrationAndGroundTruth) {
  TempFolder temp;
  auto dataset = load_kitti_sequence(make_sequence(temp.path()));
  ASSERT_TRUE(dataset) << dataset.error().message;
  ASSERT_EQ(dataset->pairs.size(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(dataset->calibration.left.width, kWidth);
  EXPECT_EQ(dataset->calibration.left.height, kHeight);
  EXPECT_EQ(dataset->pairs[2].left_stamps.device.ticks, 2'100'000'000u);
  EXPECT_EQ(dataset->pairs[2].right_stamps.host_arrival.ns, 2'100'000'000);
  EXPECT_EQ(dataset->pairs[2].left_frame_id, 2u);
  ASSERT_EQ(dataset->ground_truth.size(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(dataset->ground_truth[1].t_ns, 1'100'000'000);
  EXPECT_DOUBLE_EQ(dataset->ground_truth[1].pose.translation[2], 2.0);
  EXPECT_EQ(dataset->ground_truth_frame, GroundTruthFrame::kLeftCamera);
}

TEST(KittiSequence, WithoutPosesFileHasNoGroundTruth) {
  TempFolder temp;
  const fs::path sequence = make_sequence(temp.path());
  fs::remove(temp.path() / "poses" / "00.txt");
  auto dataset = load_kitti_sequence(sequence);
  ASSERT_TRUE(dataset) << dataset.error().message;
  EXPECT_TRUE(dataset->ground_truth.empty());
}

TEST(KittiSequence, MissingFolderIsAnIoError) {
  TempFolder temp;
  auto dataset = load_kitti_sequence(temp.path() / "sequences" / "42");
  ASSERT_FALSE(dataset);
  EXPECT_EQ(dataset.error().code, hal::ErrorCode::kIo);
  EXPECT_NE(dataset.error().message.find("sequences/42"), std::string::npos);
}

TEST(KittiSequence, ShortTimesFileIsReported) {
  TempFolder temp;
  const fs::path sequence = make_sequence(temp.path());
  write_file(sequence / "times.txt", "0.0\n0.1\n");
  auto dataset = load_kitti_sequence(sequence);
  ASSERT_FALSE(dataset);
  EXPECT_EQ(dataset.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_NE(dataset.error().message.find("times.txt: 2 time stamps for 3 image pairs"), std::string::npos)
      << dataset.error().message;
}

TEST(KittiSequence, DifferentLeftAndRightCountsAreReported) {
  TempFolder temp;
  const fs::path sequence = make_sequence(temp.path());
  fs::remove(sequence / "image_1" / "000002.png");
  auto dataset = load_kitti_sequence(sequence);
  ASSERT_FALSE(dataset);
  EXPECT_NE(dataset.error().message.find("image_0/000002.png has no image of the same name"),
            std::string::npos)
      << dataset.error().message;
  EXPECT_NE(dataset.error().message.find("has 3 images"), std::string::npos);
  EXPECT_NE(dataset.error().message.find("has 2 images"), std::string::npos) << dataset.error().message;
}

TEST(KittiSequence, MalformedCalibLineNamesTheFile) {
  TempFolder temp;
  const fs::path sequence = make_sequence(temp.path());
  write_file(sequence / "calib.txt",
             "P0: 700 0 300 0 0 700 100 0 0 0 1 0\nP1: 700 0 300 -350 0 700 100 0 0 0 1\n");
  auto dataset = load_kitti_sequence(sequence);
  ASSERT_FALSE(dataset);
  EXPECT_NE(dataset.error().message.find("calib.txt:2: P1: expected 12 numbers, found 11"),
            std::string::npos);
}

TEST(KittiSequence, PosesCountMustMatchFrames) {
  TempFolder temp;
  const fs::path sequence = make_sequence(temp.path());
  write_file(temp.path() / "poses" / "00.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n");
  auto dataset = load_kitti_sequence(sequence);
  ASSERT_FALSE(dataset);
  EXPECT_NE(dataset.error().message.find("1 poses for 3 frames"), std::string::npos);
}

// Broken images are found when played: the failing pair's receive() names the file, playback goes on.
TEST(KittiPlayback, CorruptAndMissingImagesFailTheirPairAndPlaybackGoesOn) {
  TempFolder temp;
  const fs::path sequence = make_sequence(temp.path());
  auto dataset = load_kitti_sequence(sequence);
  ASSERT_TRUE(dataset) << dataset.error().message;
  write_file(sequence / "image_1" / "000001.png", "not a png at all");
  fs::remove(sequence / "image_0" / "000002.png");

  PlaybackStereoCamera camera(std::move(*dataset));
  ASSERT_TRUE(camera.start());
  auto first = camera.receive(std::chrono::milliseconds(0));
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_EQ(first->left.image.width(), kWidth);
  EXPECT_EQ(first->left.image.format(), hal::PixelFormat::kMono8);
  EXPECT_EQ(first->left.image.row(2)[3], test_image(kWidth, kHeight, 0).at<std::uint8_t>(2, 3));

  auto corrupt = camera.receive(std::chrono::milliseconds(0));
  ASSERT_FALSE(corrupt);
  EXPECT_EQ(corrupt.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_NE(corrupt.error().message.find("image_1/000001.png"), std::string::npos) << corrupt.error().message;

  auto missing = camera.receive(std::chrono::milliseconds(0));
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, hal::ErrorCode::kIo);
  EXPECT_NE(missing.error().message.find("image_0/000002.png: No such file or directory"), std::string::npos)
      << missing.error().message;

  auto end = camera.receive(std::chrono::milliseconds(0));
  ASSERT_FALSE(end);
  EXPECT_EQ(end.error().code, hal::ErrorCode::kEndOfStream);
  EXPECT_EQ(camera.statistics().frames, 1u);
  EXPECT_EQ(camera.statistics().errors, 2u);
}

TEST(KittiPlayback, ImageOfAnotherSizeIsRefused) {
  TempFolder temp;
  const fs::path sequence = make_sequence(temp.path());
  write_png(sequence / "image_0" / "000001.png", test_image(kWidth + 2, kHeight, 1));
  auto dataset = load_kitti_sequence(sequence);
  ASSERT_TRUE(dataset) << dataset.error().message;
  PlaybackStereoCamera camera(std::move(*dataset));
  ASSERT_TRUE(camera.start());
  ASSERT_TRUE(camera.receive(std::chrono::milliseconds(0)));
  auto wrong = camera.receive(std::chrono::milliseconds(0));
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().message.find("000001.png: image is 42x30, the calibration says 40x30"),
            std::string::npos)
      << wrong.error().message;
}

}  // namespace
}  // namespace ravon::mocks::dataset
