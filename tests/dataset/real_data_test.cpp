// The real data in ../shared/data (RAVON_SHARED_DATA): KITTI 06 frames 0-50 and the head of EuRoC V1_01.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "mocks/dataset/euroc.hpp"
#include "mocks/dataset/kitti.hpp"
#include "mocks/dataset/playback_stereo_camera.hpp"
#include "test_support/shared_data.hpp"

namespace ravon::mocks::dataset {
namespace {

namespace fs = std::filesystem;

using test_support::shared_data;

#define REQUIRE_SHARED(path)                                                                                \
  if (!fs::exists(path))                                                                                    \
  GTEST_SKIP() << "shared data not found (set RAVON_SHARED_DATA to the folder holding kitti/ and euroc/); " \
                  "missing: "                                                                               \
               << (path)

TEST(RealKitti, Sequence06LoadsAndPlays) {
  const fs::path sequence = shared_data() / "kitti" / "sequences" / "06";
  REQUIRE_SHARED(sequence);
  auto dataset = load_kitti_sequence(sequence);
  ASSERT_TRUE(dataset) << dataset.error().message;
  EXPECT_EQ(dataset->pairs.size(), 51u);
  EXPECT_EQ(dataset->calibration.left.width, 1226);
  EXPECT_EQ(dataset->calibration.left.height, 370);
  EXPECT_TRUE(dataset->calibration.rectified);
  EXPECT_NEAR(-dataset->calibration.right_from_left.translation[0], 0.537, 0.001);
  EXPECT_EQ(dataset->ground_truth.size(), 51u);
  EXPECT_EQ(dataset->pairs[10].left_stamps.device.ticks, 1'000'000'000u);

  PlaybackStereoCamera camera(std::move(*dataset));
  ASSERT_TRUE(camera.start());
  std::size_t played = 0;
  while (true) {
    auto frame = camera.receive(std::chrono::milliseconds(0));
    if (!frame) {
      EXPECT_EQ(frame.error().code, hal::ErrorCode::kEndOfStream) << frame.error().message;
      break;
    }
    EXPECT_EQ(frame->left.image.width(), 1226);
    EXPECT_EQ(frame->right.image.height(), 370);
    EXPECT_EQ(frame->sequence, played);
    ++played;
  }
  EXPECT_EQ(played, 51u);
}

TEST(RealEuroc, HeadLoadsWithRawCalibrationAndGroundTruth) {
  const fs::path folder = shared_data() / "euroc" / "V1_01_easy_head";
  REQUIRE_SHARED(folder);
  auto dataset = load_euroc_sequence(folder);
  ASSERT_TRUE(dataset) << dataset.error().message;
  EXPECT_EQ(dataset->pairs.size(), 95u);
  // cam1/data.csv lists 4 more rows than cam0 after cam0's last image; they are left out and reported.
  EXPECT_EQ(dataset->unpaired.size(), 4u);
  const auto& calibration = dataset->calibration;
  EXPECT_EQ(calibration.left.width, 752);
  EXPECT_EQ(calibration.left.height, 480);
  EXPECT_FALSE(calibration.rectified);
  EXPECT_EQ(calibration.left.model, hal::DistortionModel::kRadialTangential);
  EXPECT_LT(calibration.left.distortion[0], -0.2);
  EXPECT_NE(calibration.right.distortion[0], calibration.left.distortion[0]);
  EXPECT_NE(calibration.body_from_left.translation[0], 0.0);
  const auto& t = calibration.right_from_left.translation;
  EXPECT_NEAR(std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]), 0.11, 0.01);  // the VI-Sensor's baseline
  EXPECT_LT(t[0], 0);  // the right camera is along the left camera's +x
  EXPECT_FALSE(dataset->ground_truth.empty());
  EXPECT_EQ(dataset->ground_truth_frame, GroundTruthFrame::kBody);
  EXPECT_LE(dataset->ground_truth.front().t_ns, dataset->pairs.front().left_stamps.host_arrival.ns);
  EXPECT_GE(dataset->ground_truth.back().t_ns, dataset->pairs.back().left_stamps.host_arrival.ns);

  PlaybackStereoCamera camera(std::move(*dataset));
  ASSERT_TRUE(camera.start());
  auto frame = camera.receive(std::chrono::milliseconds(0));
  ASSERT_TRUE(frame) << frame.error().message;
  EXPECT_EQ(frame->left.image.width(), 752);
  EXPECT_EQ(frame->left.stamps.device.ticks, 1403715273262142976u);
}

TEST(RealEuroc, StrictPairingReportsTheExtraRightRows) {
  const fs::path folder = shared_data() / "euroc" / "V1_01_easy_head";
  REQUIRE_SHARED(folder);
  auto dataset = load_euroc_sequence(folder, PairingPolicy::kStrict);
  ASSERT_FALSE(dataset);
  EXPECT_NE(dataset.error().message.find("cam1/data.csv:97"), std::string::npos) << dataset.error().message;
}

}  // namespace
}  // namespace ravon::mocks::dataset
