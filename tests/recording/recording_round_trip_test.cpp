#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "../dataset/temp_folder.hpp"
#include "mocks/dataset/euroc.hpp"
#include "mocks/dataset/image_files.hpp"
#include "mocks/dataset/text.hpp"
#include "mocks/dataset/trajectory_files.hpp"
#include "mocks/recording/recording_csv.hpp"
#include "mocks/recording/recording_reader.hpp"
#include "mocks/recording/recording_writer.hpp"
#include "recording_fixtures.hpp"

namespace ravon::mocks::recording {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using mocks::testing::TempFolder;

constexpr int kWidth = 48;
constexpr int kHeight = 32;
constexpr int kFrames = 5;

bool same_pixels(const hal::Image& a, const hal::Image& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.format() != b.format()) return false;
  for (int y = 0; y < a.height(); ++y) {
    if (std::memcmp(a.row(y), b.row(y),
                    static_cast<std::size_t>(a.width()) * hal::bytes_per_pixel(a.format())) != 0) {
      return false;
    }
  }
  return true;
}

void expect_same_stamps(const hal::Stamps& a, const hal::Stamps& b) {
  EXPECT_EQ(a.device, b.device);
  EXPECT_EQ(a.host_arrival, b.host_arrival);
  EXPECT_EQ(a.system, b.system);
}

void expect_same_intrinsics(const hal::CameraIntrinsics& a, const hal::CameraIntrinsics& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.fx, b.fx);
  EXPECT_EQ(a.fy, b.fy);
  EXPECT_EQ(a.cx, b.cx);
  EXPECT_EQ(a.cy, b.cy);
  EXPECT_EQ(a.model, b.model);
  EXPECT_EQ(a.distortion, b.distortion);
}

void expect_near_transform(const hal::RigidTransform& a, const hal::RigidTransform& b, double tolerance) {
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(a.rotation[i], b.rotation[i], tolerance) << "rotation " << i;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(a.translation[i], b.translation[i], tolerance) << "translation " << i;
}

std::string file_text(const fs::path& file) {
  return dataset::read_text_file(file).value();
}

class RecordingRoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    auto writer = RecordingWriter::create(root_);
    ASSERT_TRUE(writer) << writer.error().message;
    ASSERT_TRUE(writer->write_calibration(calibration_));
    for (int i = 0; i < kFrames; ++i) {
      frames_.push_back(testing::stereo_frame(i, kWidth, kHeight));
      ASSERT_TRUE(writer->write_stereo_frame(frames_.back()));
      wheels_.push_back(testing::wheel_sample(i));
      ASSERT_TRUE(writer->write_wheel_sample(wheels_.back()));
      poses_.push_back({1'700'000'000'000'000'000 + i * 33'333'333LL,
                        {{0.36, 0.48, -0.8, -0.8, 0.6, 0, 0.48, 0.64, 0.6}, {1.5 * i, -2.25, 1e-9 * i}}});
      ASSERT_TRUE(writer->write_ground_truth(poses_.back()));
      masks_.push_back(testing::pattern_image(kWidth / 2, kHeight / 2, 90 + i));
      ASSERT_TRUE(writer->write_mask(5'000 + i, masks_.back()));
    }
    for (const hal::CanFrame& frame : testing::can_frames()) ASSERT_TRUE(writer->write_can_frame(frame));
    ASSERT_TRUE(writer->sync());
  }

  TempFolder temp_;
  fs::path root_ = temp_.path() / "recording";
  hal::StereoCalibration calibration_ = testing::raw_calibration(kWidth, kHeight);
  std::vector<hal::StereoFrame> frames_;
  std::vector<hal::WheelSample> wheels_;
  std::vector<hal::StampedPose> poses_;
  std::vector<hal::Image> masks_;
};

TEST_F(RecordingRoundTrip, StereoPlaysBackWithTheOriginalImagesStampsAndIds) {
  auto camera = open_recording_camera(root_);
  ASSERT_TRUE(camera) << camera.error().message;
  ASSERT_TRUE((*camera)->start());
  for (const hal::StereoFrame& original : frames_) {
    auto frame = (*camera)->receive(0ms);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_TRUE(same_pixels(frame->left.image, original.left.image));
    EXPECT_TRUE(same_pixels(frame->right.image, original.right.image));
    expect_same_stamps(frame->left.stamps, original.left.stamps);
    expect_same_stamps(frame->right.stamps, original.right.stamps);
    EXPECT_EQ(frame->left.frame_id, original.left.frame_id);
    EXPECT_EQ(frame->right.frame_id, original.right.frame_id);
    EXPECT_EQ(frame->sequence, original.sequence);
  }
  EXPECT_EQ((*camera)->receive(0ms).error().code, hal::ErrorCode::kEndOfStream);
}

TEST_F(RecordingRoundTrip, CalibrationReadsBackValueIdentical) {
  auto stereo = RecordingReader::open(root_)->stereo();
  ASSERT_TRUE(stereo) << stereo.error().message;
  expect_same_intrinsics(stereo->calibration.left, calibration_.left);
  expect_same_intrinsics(stereo->calibration.right, calibration_.right);
  EXPECT_EQ(stereo->calibration.body_from_left.rotation, calibration_.body_from_left.rotation);
  EXPECT_EQ(stereo->calibration.body_from_left.translation, calibration_.body_from_left.translation);
  // right_from_left is stored as cam1's T_BS = body_from_left * left_from_right and recomputed on reading.
  expect_near_transform(stereo->calibration.right_from_left, calibration_.right_from_left, 1e-12);
  EXPECT_FALSE(stereo->calibration.rectified);
}

TEST_F(RecordingRoundTrip, EurocReadersSeeStandardDataCsv) {
  auto stereo = dataset::load_euroc_sequence(root_);
  ASSERT_TRUE(stereo) << stereo.error().message;
  ASSERT_EQ(stereo->pairs.size(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(stereo->pairs[1].left_stamps.host_arrival.ns, recording_time_ns(frames_[1].left.stamps));
  const std::string csv = file_text(root_ / "cam0" / "data.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n') + 1), kImageStreamHeader);
}

TEST_F(RecordingRoundTrip, WheelSamplesAreValueIdentical) {
  auto samples = RecordingReader::open(root_)->wheel_samples();
  ASSERT_TRUE(samples) << samples.error().message;
  ASSERT_EQ(samples->size(), wheels_.size());
  for (std::size_t i = 0; i < wheels_.size(); ++i) {
    expect_same_stamps((*samples)[i].stamps, wheels_[i].stamps);
    EXPECT_EQ((*samples)[i].sequence, wheels_[i].sequence);
    EXPECT_EQ((*samples)[i].ticks, wheels_[i].ticks);
    EXPECT_EQ((*samples)[i].steering_rad, wheels_[i].steering_rad);
    EXPECT_EQ((*samples)[i].status, wheels_[i].status);
  }
}

TEST_F(RecordingRoundTrip, CanFramesAreValueIdentical) {
  auto frames = RecordingReader::open(root_)->can_frames();
  ASSERT_TRUE(frames) << frames.error().message;
  const auto originals = testing::can_frames();
  ASSERT_EQ(frames->size(), originals.size());
  for (std::size_t i = 0; i < originals.size(); ++i) {
    const hal::CanFrame& a = (*frames)[i];
    const hal::CanFrame& b = originals[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.extended, b.extended);
    EXPECT_EQ(a.fd, b.fd);
    EXPECT_EQ(a.remote, b.remote);
    EXPECT_EQ(a.length, b.length);
    EXPECT_EQ(a.data, b.data);
    EXPECT_EQ(a.received, b.received);
    EXPECT_EQ(a.stamp_source, b.stamp_source);
    EXPECT_EQ(a.adapter_time, b.adapter_time);
  }
}

TEST_F(RecordingRoundTrip, GroundTruthReadsBackFromBothFiles) {
  auto csv_poses = RecordingReader::open(root_)->ground_truth();
  ASSERT_TRUE(csv_poses) << csv_poses.error().message;
  auto tum_poses = dataset::parse_tum_trajectory(
      file_text(root_ / "state_groundtruth_estimate0" / "groundtruth_tum.txt"), "groundtruth_tum.txt");
  ASSERT_TRUE(tum_poses) << tum_poses.error().message;
  for (const auto* poses : {&*csv_poses, &*tum_poses}) {
    ASSERT_EQ(poses->size(), poses_.size());
    for (std::size_t i = 0; i < poses_.size(); ++i) {
      EXPECT_EQ((*poses)[i].t_ns, poses_[i].t_ns);
      EXPECT_EQ((*poses)[i].pose.translation, poses_[i].pose.translation);
      // The rotation goes through a unit quaternion.
      expect_near_transform((*poses)[i].pose, poses_[i].pose, 1e-15 * 16);
    }
  }
}

TEST_F(RecordingRoundTrip, MasksAreValueIdentical) {
  auto reader = RecordingReader::open(root_);
  auto entries = reader->mask_entries();
  ASSERT_TRUE(entries) << entries.error().message;
  ASSERT_EQ(entries->size(), masks_.size());
  dataset::ImageFileReader images;
  for (std::size_t i = 0; i < masks_.size(); ++i) {
    EXPECT_EQ((*entries)[i].t_ns, 5'000 + static_cast<std::int64_t>(i));
    auto mask = images.read(reader->mask_file((*entries)[i]));
    ASSERT_TRUE(mask) << mask.error().message;
    EXPECT_TRUE(same_pixels(*mask, masks_[i]));
  }
}

// Formatting what was parsed gives the same bytes back. (Ground truth is not in this list: its rotation
// goes through a quaternion, so it is compared by value in GroundTruthReadsBackFromBothFiles.)
// Parses `file`, formats every row again after `header`, and returns the text.
template <typename Parse, typename Format>
std::string reformatted(const std::string& csv, std::string_view header, Parse parse, Format format) {
  std::string text(header);
  auto rows = parse(csv, "file");
  EXPECT_TRUE(rows) << rows.error().message;
  if (rows) {
    for (const auto& row : *rows) format(row, text);
  }
  return text;
}

// Formatting what was parsed gives the same bytes back. (Ground truth is not in this list: its rotation
// goes through a quaternion, so it is compared by value in GroundTruthReadsBackFromBothFiles.)
TEST_F(RecordingRoundTrip, CsvFilesReformatByteIdentical) {
  const std::string stamps = file_text(root_ / "cam1" / "stamps.csv");
  EXPECT_EQ(reformatted(stamps, kCameraStampsHeader, parse_camera_stamps_csv, format_camera_stamps_row),
            stamps);
  const std::string wheels = file_text(root_ / "wheels0" / "data.csv");
  EXPECT_EQ(reformatted(wheels, kWheelsHeader, parse_wheels_csv, format_wheel_row), wheels);
  const std::string can = file_text(root_ / "can0" / "data.csv");
  EXPECT_EQ(reformatted(can, kCanHeader, parse_can_csv, format_can_row), can);
}

TEST_F(RecordingRoundTrip, WhatWasWrittenIsReadableWhileTheWriterIsStillOpen) {
  auto writer = RecordingWriter::create(temp_.path() / "open");
  ASSERT_TRUE(writer);
  ASSERT_TRUE(writer->write_calibration(calibration_));
  ASSERT_TRUE(writer->write_stereo_frame(frames_[0]));
  ASSERT_TRUE(writer->write_wheel_sample(wheels_[0]));
  // No flush, no destructor: a process killed now leaves exactly this on disk.
  auto stereo = RecordingReader::open(temp_.path() / "open")->stereo();
  ASSERT_TRUE(stereo) << stereo.error().message;
  EXPECT_EQ(stereo->pairs.size(), 1u);
  EXPECT_EQ(RecordingReader::open(temp_.path() / "open")->wheel_samples()->size(), 1u);
}

TEST(RecordingWriterChecks, RefusesBadInputWithClearErrors) {
  TempFolder temp;
  mocks::testing::write_file(temp.path() / "used" / "x.txt", "x");
  auto used = RecordingWriter::create(temp.path() / "used");
  ASSERT_FALSE(used);
  EXPECT_EQ(used.error().code, hal::ErrorCode::kConfig);

  auto writer = RecordingWriter::create(temp.path() / "new");
  ASSERT_TRUE(writer);
  auto early = writer->write_stereo_frame(testing::stereo_frame(0, kWidth, kHeight));
  ASSERT_FALSE(early);
  EXPECT_EQ(early.error().code, hal::ErrorCode::kConfig);

  ASSERT_TRUE(writer->write_calibration(testing::raw_calibration(kWidth, kHeight)));
  auto wrong_size = writer->write_stereo_frame(testing::stereo_frame(0, kWidth + 1, kHeight));
  ASSERT_FALSE(wrong_size);
  EXPECT_NE(wrong_size.error().message.find("49x32, the calibration says 48x32"), std::string::npos);

  ASSERT_TRUE(writer->write_stereo_frame(testing::stereo_frame(1, kWidth, kHeight)));
  auto backwards = writer->write_stereo_frame(testing::stereo_frame(0, kWidth, kHeight));
  ASSERT_FALSE(backwards);
  EXPECT_EQ(backwards.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_NE(backwards.error().message.find("is not after the previous image"), std::string::npos);

  auto bayer = testing::stereo_frame(2, kWidth, kHeight);
  bayer.left.image = hal::Image::allocate(kWidth, kHeight, hal::PixelFormat::kBayerRG8);
  auto refused = writer->write_stereo_frame(bayer);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("BayerRG8"), std::string::npos);

  // Refused input is not an I/O failure: the recording goes on.
  EXPECT_TRUE(writer->write_stereo_frame(testing::stereo_frame(3, kWidth, kHeight)));
  auto stereo = RecordingReader::open(temp.path() / "new")->stereo();
  ASSERT_TRUE(stereo) << stereo.error().message;
  EXPECT_EQ(stereo->pairs.size(), 2u);
}

TEST_F(RecordingRoundTrip, LoadStereoSourceKeepsTheOriginalStamps) {
  auto stereo = load_stereo_source(root_);
  ASSERT_TRUE(stereo) << stereo.error().message;
  ASSERT_EQ(stereo->pairs.size(), frames_.size());
  expect_same_stamps(stereo->pairs[3].right_stamps, frames_[3].right.stamps);
  auto absent = load_stereo_source(temp_.path() / "absent");
  ASSERT_FALSE(absent);
  EXPECT_EQ(absent.error().code, hal::ErrorCode::kIo);
}

TEST_F(RecordingRoundTrip, TheCalibrationCannotChangeAfterTheFirstFrame) {
  auto writer = RecordingWriter::create(temp_.path() / "second");
  ASSERT_TRUE(writer);
  ASSERT_TRUE(writer->write_calibration(calibration_));
  ASSERT_TRUE(writer->write_calibration(calibration_));
  ASSERT_TRUE(writer->write_stereo_frame(frames_[0]));
  auto late = writer->write_calibration(calibration_);
  ASSERT_FALSE(late);
  EXPECT_EQ(late.error().code, hal::ErrorCode::kConfig);
}

TEST(TumRows, NegativeAndLargeTimesAreExactDecimals) {
  std::string text;
  format_tum_row({-1'500'000'001, {}}, text);
  format_tum_row({9'223'372'036'000'000'007, {}}, text);
  EXPECT_EQ(text, "-1.500000001 0 0 0 0 0 0 1\n9223372036.000000007 0 0 0 0 0 0 1\n");
  auto poses = dataset::parse_tum_trajectory(text, "t.txt");
  ASSERT_TRUE(poses) << poses.error().message;
  EXPECT_EQ((*poses)[0].t_ns, -1'500'000'001);
  EXPECT_EQ((*poses)[1].t_ns, 9'223'372'036'000'000'007);
}

TEST(RecordingReaderChecks, AbsentStreamsAndFoldersAreIoErrors) {
  TempFolder temp;
  EXPECT_EQ(RecordingReader::open(temp.path() / "none").error().code, hal::ErrorCode::kIo);
  auto reader = RecordingReader::open(temp.path());
  ASSERT_TRUE(reader);
  EXPECT_FALSE(reader->has_stream("wheels0"));
  auto wheels = reader->wheel_samples();
  ASSERT_FALSE(wheels);
  EXPECT_EQ(wheels.error().code, hal::ErrorCode::kIo);
  EXPECT_NE(wheels.error().message.find("wheels0/data.csv"), std::string::npos);
}

}  // namespace
}  // namespace ravon::mocks::recording
