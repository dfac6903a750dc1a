// Every text parser, fed thousands of mutations of a valid file, returns a value or an error that names
// the file; it never crashes, hangs or throws (run under ASan/UBSan to catch memory errors too). A
// deterministic stand-in until the libFuzzer targets exist.
#include <gtest/gtest.h>

#include <functional>
#include <opencv2/core.hpp>
#include <random>
#include <string>

#include "mocks/dataset/euroc.hpp"
#include "mocks/dataset/kitti.hpp"
#include "mocks/dataset/opencv_stereo_calibration.hpp"
#include "mocks/dataset/trajectory_files.hpp"
#include "mocks/recording/recording_csv.hpp"
#include "recording_fixtures.hpp"

namespace ravon::mocks::recording {
namespace {

constexpr int kMutations = 2000;
constexpr std::string_view kFileName = "mutated.txt";

std::string mutate(std::string text, std::mt19937& random) {
  static constexpr std::string_view kAlphabet = "0123456789.,-+eE \t\n\r#:[]{}naNfi%x\"'";
  const int edits = 1 + static_cast<int>(random() % 4);
  for (int i = 0; i < edits; ++i) {
    const std::size_t at = text.empty() ? 0 : random() % text.size();
    switch (random() % 4) {
      case 0:
        if (!text.empty()) text[at] = kAlphabet[random() % kAlphabet.size()];
        break;
      case 1:
        text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), kAlphabet[random() % kAlphabet.size()]);
        break;
      case 2:
        if (!text.empty()) text.erase(at, 1 + random() % 8);
        break;
      default:
        text.insert(at, text.substr(random() % (text.size() + 1), random() % 32));
        break;
    }
  }
  return text;
}

// Calls `parse` on mutations of `valid`; every failure must be a non-empty message naming the file.
template <typename Parse>
void survives_mutations(const std::string& valid, Parse parse, unsigned seed) {
  ASSERT_TRUE(parse(valid, kFileName)) << "the unmutated input must parse";
  std::mt19937 random(seed);
  int failures = 0;
  for (int i = 0; i < kMutations; ++i) {
    const std::string text = mutate(valid, random);
    auto result = parse(text, kFileName);
    if (!result) {
      ++failures;
      ASSERT_EQ(result.error().message.rfind(kFileName, 0), 0u) << result.error().message << "\ninput:\n"
                                                                << text;
    }
  }
  EXPECT_GT(failures, 0) << "no mutation was refused: the parser checks nothing";
}

std::string wheels_text() {
  std::string text(kWheelsHeader);
  for (int i = 0; i < 4; ++i) format_wheel_row(testing::wheel_sample(i), text);
  return text;
}

std::string can_text() {
  std::string text(kCanHeader);
  for (const auto& frame : testing::can_frames()) format_can_row(frame, text);
  return text;
}

std::string stamps_text() {
  std::string text(kCameraStampsHeader);
  for (int i = 0; i < 4; ++i) {
    const auto frame = testing::stereo_frame(i, 4, 4);
    format_camera_stamps_row(
        {recording_time_ns(frame.left.stamps), frame.right.stamps, frame.right.frame_id, 7}, text);
  }
  return text;
}

std::string opencv_text() {
  cv::FileStorage storage(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  storage << "image_width" << 640 << "image_height" << 480;
  storage << "K1" << (cv::Mat_<double>(3, 3) << 500, 0, 320, 0, 501, 240, 0, 0, 1);
  storage << "D1" << (cv::Mat_<double>(1, 5) << -0.3, 0.1, 0.001, -0.002, 0.01);
  storage << "K2" << (cv::Mat_<double>(3, 3) << 502, 0, 318, 0, 503, 242, 0, 0, 1);
  storage << "D2" << (cv::Mat_<double>(1, 4) << -0.29, 0.09, 0.0, 0.0);
  storage << "R" << cv::Mat::eye(3, 3, CV_64F);
  storage << "T" << (cv::Mat_<double>(3, 1) << -0.12, 0, 0);
  return storage.releaseAndGetString();
}

TEST(ParserMutations, KittiFiles) {
  survives_mutations(
      "P0: 700 0 300 0 0 700 100 0 0 0 1 0\nP1: 700 0 300 -350 0 700 100 0 0 0 1 0\n"
      "Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n",
      dataset::parse_kitti_calib, 1);
  survives_mutations("0.000000e+00\n1.000000e-01\n2.000000e-01\n", dataset::parse_kitti_times, 2);
  survives_mutations("1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0.5 0 1 0 0 0 0 1 1.25\n", dataset::parse_kitti_poses,
                     3);
}

TEST(ParserMutations, AslFiles) {
  survives_mutations("#timestamp [ns],filename\n5,5.png\n7,7.png\n", dataset::parse_image_stream_csv, 4);
  const auto calibration = testing::raw_calibration(752, 480);
  survives_mutations(format_asl_camera_yaml(calibration.left, calibration.body_from_left, false, "cam0"),
                     dataset::parse_asl_camera_yaml, 5);
  survives_mutations(
      "#t\n1403715273262142976,0.87,2.18,0.94,0.06,-0.82,-0.1,-0.55\n"
      "1403715273267142912,0.87,2.18,0.94,0.06,-0.82,-0.1,-0.55\n",
      dataset::parse_euroc_groundtruth_csv, 6);
  survives_mutations(
      "# t x y z qx qy qz qw\n1403715273.26214 0.878895 2.183400 0.948427 -0.824237 -0.106942 "
      "-0.551702 0.069433\n",
      dataset::parse_tum_trajectory, 7);
}

TEST(ParserMutations, OpenCvStereoCalibration) {
  survives_mutations(opencv_text(), dataset::parse_opencv_stereo_calibration, 8);
}

TEST(ParserMutations, RecordingCsvFiles) {
  survives_mutations(wheels_text(), parse_wheels_csv, 9);
  survives_mutations(can_text(), parse_can_csv, 10);
  survives_mutations(stamps_text(), parse_camera_stamps_csv, 11);
}

}  // namespace
}  // namespace ravon::mocks::recording
