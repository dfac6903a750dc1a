#include "mocks/dataset/euroc.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "mocks/dataset/playback_stereo_camera.hpp"
#include "mocks/dataset/trajectory_files.hpp"
#include "temp_folder.hpp"

namespace ravon::mocks::dataset {
namespace {

namespace fs = std::filesystem;
using testing::TempFolder;
using testing::test_image;
using testing::write_file;
using testing::write_png;

constexpr int kEurocWidth = 32;
constexpr int kEurocHeight = 24;

// A camera looking along the body's x, image x along the body's -y, placed at body y = `y`.
std::string sensor_yaml(double y,
                        std::string_view intrinsics = "intrinsics: [458.5, 457.25, 16.5, 12.25]\n") {
  return "%YAML:1.0\n"
         "sensor_type: camera\n"
         "T_BS:\n"
         "  cols: 4\n"
         "  rows: 4\n"
         "  data: [0.0, 0.0, 1.0, 0.0,\n"
         "         -1.0, 0.0, 0.0, " +
         std::to_string(y) +
         ",\n"
         "         0.0, -1.0, 0.0, 0.0,\n"
         "         0.0, 0.0, 0.0, 1.0]\n"
         "rate_hz: 20\n"
         "resolution: [32, 24]\n"
         "camera_model: pinhole\n" +
         std::string(intrinsics) +
         "distortion_model: radial-tangential\n"
         "distortion_coefficients: [-0.28, 0.07, 0.0002, 1.7e-05]\n";
}

void write_camera(const fs::path& folder, const std::vector<std::int64_t>& stamps, double y, int seed) {
  std::string csv = "#timestamp [ns],filename\n";
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    const std::string name = std::to_string(stamps[i]) + ".png";
    csv += std::to_string(stamps[i]) + "," + name + "\n";
    write_png(folder / "data" / name, test_image(kEurocWidth, kEurocHeight, seed + static_cast<int>(i)));
  }
  write_file(folder / "data.csv", csv);
  write_file(folder / "sensor.yaml", sensor_yaml(y));
}

const std::vector<std::int64_t> kStamps = {1000000000, 1050000000, 1100000000};

fs::path make_euroc(const fs::path& root, const std::vector<std::int64_t>& left_stamps = kStamps,
                    const std::vector<std::int64_t>& right_stamps = kStamps) {
  const fs::path mav0 = root / "mav0";
  write_camera(mav0 / "cam0", left_stamps, 0.1, 0);
  write_camera(mav0 / "cam1", right_stamps, -0.1, 50);
  write_file(
      mav0 / "state_groundtruth_estimate0" / "data.csv",
      "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], q_RS_z []\n"
      "999000000,1,2,3,1,0,0,0\n"
      "1050000000,1.5,2,3,0.7071067811865476,0,0,0.7071067811865476\n");
  return root;
}

TEST(AslCameraYaml, ReadsIntrinsicsDistortionAndExtrinsics) {
  auto sensor = parse_asl_camera_yaml(sensor_yaml(-0.1), "sensor.yaml");
  ASSERT_TRUE(sensor) << sensor.error().message;
  EXPECT_EQ(sensor->intrinsics.width, 32);
  EXPECT_DOUBLE_EQ(sensor->intrinsics.fy, 457.25);
  EXPECT_EQ(sensor->intrinsics.model, hal::DistortionModel::kRadialTangential);
  EXPECT_DOUBLE_EQ(sensor->intrinsics.distortion[3], 1.7e-05);
  EXPECT_DOUBLE_EQ(sensor->intrinsics.distortion[4], 0);
  EXPECT_DOUBLE_EQ(sensor->body_from_camera.translation[1], -0.1);
  EXPECT_DOUBLE_EQ(sensor->body_from_camera.rotation[2], 1.0);
}

TEST(AslCameraYaml, WithoutIntrinsicsIsAnError) {
  auto sensor = parse_asl_camera_yaml(sensor_yaml(-0.1, ""), "cam0/sensor.yaml");
  ASSERT_FALSE(sensor);
  EXPECT_EQ(sensor.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_EQ(sensor.error().message, "cam0/sensor.yaml: missing key 'intrinsics'");
}

TEST(AslCameraYaml, ShortIntrinsicsAndNanNameTheLine) {
  auto short_list = parse_asl_camera_yaml(sensor_yaml(-0.1, "intrinsics: [458.5, 457.25, 16.5]\n"), "s.yaml");
  ASSERT_FALSE(short_list);
  EXPECT_EQ(short_list.error().message, "s.yaml:13: intrinsics: expected a list of 4 numbers");
  auto nan = parse_asl_camera_yaml(sensor_yaml(-0.1, "intrinsics: [458.5, nan, 16.5, 12]\n"), "s.yaml");
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().message.find("s.yaml:13: intrinsics: 'nan' is not finite"), std::string::npos)
      << nan.error().message;
}

TEST(AslCameraYaml, BrokenYamlNamesTheLine) {
  auto sensor = parse_asl_camera_yaml("resolution: [32, 24\nintrinsics: [1, 2, 3, 4]\n", "s.yaml");
  ASSERT_FALSE(sensor);
  EXPECT_EQ(sensor.error().message.rfind("s.yaml:", 0), 0u) << sensor.error().message;
  EXPECT_NE(sensor.error().message.find("YAML"), std::string::npos);
}

TEST(AslCameraYaml, DeepNestingIsAnErrorNotACrash) {
  const std::string deep = "intrinsics: " + std::string(50'000, '[') + "\n";
  auto sensor = parse_asl_camera_yaml(deep, "s.yaml");
  ASSERT_FALSE(sensor);
  EXPECT_NE(sensor.error().message.find("nested deeper than 32 levels"), std::string::npos);
}

TEST(ImageStreamCsv, RowsMustBeIncreasingAndPlain) {
  auto entries = parse_image_stream_csv("#timestamp [ns],filename\n5,5.png\r\n7, 7.png\n", "data.csv");
  ASSERT_TRUE(entries) << entries.error().message;
  ASSERT_EQ(entries->size(), 2u);
  EXPECT_EQ((*entries)[1].file_name, "7.png");
  EXPECT_EQ((*entries)[1].line, 3u);
  auto repeated = parse_image_stream_csv("5,5.png\n5,6.png\n", "data.csv");
  ASSERT_FALSE(repeated);
  EXPECT_EQ(repeated.error().message, "data.csv:2: timestamp '5' is not after the previous one");
  auto escaping = parse_image_stream_csv("5,../../etc/passwd\n", "data.csv");
  ASSERT_FALSE(escaping);
  EXPECT_NE(escaping.error().message.find("not a plain file name"), std::string::npos);
  auto three = parse_image_stream_csv("5,5.png,x\n", "data.csv");
  ASSERT_FALSE(three);
  EXPECT_EQ(three.error().message, "data.csv:1: expected 'timestamp_ns,filename', found 3 columns");
}

TEST(EurocSequence, LoadsAtTheMav0LevelAndAtItsParent) {
  TempFolder temp;
  make_euroc(temp.path());
  for (const fs::path& folder : {temp.path(), temp.path() / "mav0"}) {
    auto dataset = load_euroc_sequence(folder);
    ASSERT_TRUE(dataset) << dataset.error().message;
    ASSERT_EQ(dataset->pairs.size(), 3u);
    EXPECT_EQ(dataset->pairs[1].left_stamps.device.ticks, 1050000000u);
    EXPECT_EQ(dataset->pairs[1].right_stamps.host_arrival.ns, 1050000000);
    EXPECT_EQ(dataset->pairs[1].left_file.filename(), "1050000000.png");
    EXPECT_TRUE(dataset->unpaired.empty());
  }
}

TEST(EurocSequence, RightFromLeftComesFromBothTbs) {
  TempFolder temp;
  auto dataset = load_euroc_sequence(make_euroc(temp.path()));
  ASSERT_TRUE(dataset) << dataset.error().message;
  const auto& calibration = dataset->calibration;
  EXPECT_FALSE(calibration.rectified);
  EXPECT_DOUBLE_EQ(calibration.left.fx, 458.5);
  EXPECT_DOUBLE_EQ(calibration.body_from_left.translation[1], 0.1);
  // The right camera sits 0.2 m along the left camera's +x, so a left-frame point moves by -0.2 m in x.
  EXPECT_NEAR(calibration.right_from_left.translation[0], -0.2, 1e-12);
  EXPECT_NEAR(calibration.right_from_left.translation[1], 0, 1e-12);
  EXPECT_NEAR(calibration.right_from_left.rotation[0], 1, 1e-12);
}

TEST(EurocSequence, GroundTruthFromDataCsv) {
  TempFolder temp;
  auto dataset = load_euroc_sequence(make_euroc(temp.path()));
  ASSERT_TRUE(dataset) << dataset.error().message;
  ASSERT_EQ(dataset->ground_truth.size(), 2u);
  EXPECT_EQ(dataset->ground_truth_frame, GroundTruthFrame::kBody);
  EXPECT_EQ(dataset->ground_truth[1].t_ns, 1050000000);
  EXPECT_DOUBLE_EQ(dataset->ground_truth[1].pose.translation[0], 1.5);
  EXPECT_NEAR(dataset->ground_truth[1].pose.rotation[1], -1, 1e-12);  // 90 degrees about z
}

TEST(EurocSequence, MissingFolderIsAnIoError) {
  TempFolder temp;
  auto dataset = load_euroc_sequence(temp.path() / "nowhere");
  ASSERT_FALSE(dataset);
  EXPECT_EQ(dataset.error().code, hal::ErrorCode::kIo);
  EXPECT_NE(dataset.error().message.find("nowhere"), std::string::npos);
  auto empty = load_euroc_sequence(temp.path());
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().message.find("cam0"), std::string::npos);
}

TEST(EurocSequence, MissingSensorYamlIsNamed) {
  TempFolder temp;
  make_euroc(temp.path());
  fs::remove(temp.path() / "mav0" / "cam1" / "sensor.yaml");
  auto dataset = load_euroc_sequence(temp.path());
  ASSERT_FALSE(dataset);
  EXPECT_EQ(dataset.error().code, hal::ErrorCode::kIo);
  EXPECT_NE(dataset.error().message.find("cam1/sensor.yaml: No such file or directory"), std::string::npos)
      << dataset.error().message;
}

TEST(EurocPairing, ExtraFramesAtTheEndAreTrimmedAndReported) {
  TempFolder temp;
  auto right = kStamps;
  right.push_back(1150000000);
  auto dataset = load_euroc_sequence(make_euroc(temp.path(), kStamps, right));
  ASSERT_TRUE(dataset) << dataset.error().message;
  EXPECT_EQ(dataset->pairs.size(), 3u);
  ASSERT_EQ(dataset->unpaired.size(), 1u);
  EXPECT_NE(dataset->unpaired[0].find("cam1/data.csv:5: image 1150000000.png"), std::string::npos)
      << dataset->unpaired[0];
  PlaybackStereoCamera camera(std::move(*dataset));
  EXPECT_EQ(camera.statistics().drops, 1u);
}

TEST(EurocPairing, CountsThatDifferAreAnErrorWhenStrict) {
  TempFolder temp;
  auto right = kStamps;
  right.push_back(1150000000);
  auto dataset = load_euroc_sequence(make_euroc(temp.path(), kStamps, right), PairingPolicy::kStrict);
  ASSERT_FALSE(dataset);
  EXPECT_EQ(dataset.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_NE(dataset.error().message.find("has no partner"), std::string::npos);
  EXPECT_NE(dataset.error().message.find("lists 3"), std::string::npos) << dataset.error().message;
  EXPECT_NE(dataset.error().message.find("lists 4"), std::string::npos);
}

TEST(EurocPairing, AFrameMissingInTheMiddleIsAnErrorUnlessDropping) {
  TempFolder temp;
  const std::vector<std::int64_t> right = {kStamps[0], kStamps[2]};
  make_euroc(temp.path(), kStamps, right);
  auto trimmed = load_euroc_sequence(temp.path());
  ASSERT_FALSE(trimmed);
  EXPECT_NE(trimmed.error().message.find("cam0/data.csv:3: image 1050000000.png"), std::string::npos)
      << trimmed.error().message;
  auto dropped = load_euroc_sequence(temp.path(), PairingPolicy::kDropUnpaired);
  ASSERT_TRUE(dropped) << dropped.error().message;
  EXPECT_EQ(dropped->pairs.size(), 2u);
  EXPECT_EQ(dropped->pairs[1].left_stamps.device.ticks, static_cast<std::uint64_t>(kStamps[2]));
  EXPECT_EQ(dropped->unpaired.size(), 1u);
}

TEST(EurocPlayback, ImageListedButAbsentFailsItsPairNamingTheFile) {
  TempFolder temp;
  make_euroc(temp.path());
  fs::remove(temp.path() / "mav0" / "cam1" / "data" / "1000000000.png");
  auto dataset = load_euroc_sequence(temp.path());
  ASSERT_TRUE(dataset) << dataset.error().message;
  PlaybackStereoCamera camera(std::move(*dataset));
  ASSERT_TRUE(camera.start());
  auto missing = camera.receive(std::chrono::milliseconds(0));
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("cam1/data/1000000000.png"), std::string::npos);
  auto next = camera.receive(std::chrono::milliseconds(0));
  ASSERT_TRUE(next) << next.error().message;
  EXPECT_EQ(next->sequence, 1u);
  EXPECT_EQ(next->right.image.row(0)[0], test_image(kEurocWidth, kEurocHeight, 51).at<std::uint8_t>(0, 0));
}

TEST(Trajectories, TumAndEurocCsvErrorsNameTheLine) {
  auto tum = parse_tum_trajectory("# t x y z qx qy qz qw\n1.5 0 0 0 0 0 0 1\n2.5 0 0 0 0 0 0\n", "gt.txt");
  ASSERT_FALSE(tum);
  EXPECT_EQ(tum.error().message, "gt.txt:3: expected 8 values 't x y z qx qy qz qw', found 7");
  auto zero_quaternion = parse_euroc_groundtruth_csv("1,0,0,0,0,0,0,0\n", "data.csv");
  ASSERT_FALSE(zero_quaternion);
  EXPECT_NE(zero_quaternion.error().message.find("data.csv:1: quaternion has length"), std::string::npos);
  auto good = parse_tum_trajectory("1403715273.26214 1 2 3 0 0 0 1\n", "gt.txt");
  ASSERT_TRUE(good) << good.error().message;
  EXPECT_EQ((*good)[0].t_ns, 1403715273262140000);
}

}  // namespace
}  // namespace ravon::mocks::dataset
