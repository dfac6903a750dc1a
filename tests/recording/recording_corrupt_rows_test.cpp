#include <gtest/gtest.h>

#include <filesystem>

#include "../dataset/temp_folder.hpp"
#include "mocks/dataset/euroc.hpp"
#include "mocks/dataset/text.hpp"
#include "mocks/recording/recording_csv.hpp"
#include "mocks/recording/recording_reader.hpp"
#include "mocks/recording/recording_writer.hpp"
#include "recording_fixtures.hpp"

namespace ravon::mocks::recording {
namespace {

namespace fs = std::filesystem;

std::string wheel_rows(int count) {
  std::string text(kWheelsHeader);
  for (int i = 0; i < count; ++i) format_wheel_row(testing::wheel_sample(i), text);
  return text;
}

// Replaces the `line`-th line (1-based) of `text`.
std::string with_line(const std::string& text, int line, const std::string& replacement) {
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  return text.substr(0, start) + replacement + text.substr(end);
}

TEST(CorruptRows, WheelRowWithAMissingColumn) {
  const std::string text = with_line(wheel_rows(3), 3, "1,2,3,4,5,,7,8,9,10,11,0.1,0.2,0.3,0.4");
  auto samples = parse_wheels_csv(text, "wheels0/data.csv");
  ASSERT_FALSE(samples);
  EXPECT_EQ(samples.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_EQ(samples.error().message, "wheels0/data.csv:3: expected 16 columns, found 15");
}

TEST(CorruptRows, WheelRowWithTextForTicksOrNanSteering) {
  auto ticks = parse_wheels_csv(with_line(wheel_rows(2), 2, "5,1,1,8,5,,1,x,0,0,0,0,0,0,0,0"), "w.csv");
  ASSERT_FALSE(ticks);
  EXPECT_EQ(ticks.error().message, "w.csv:2: ticks of wheel 0: 'x' is not an integer");
  auto steering = parse_wheels_csv(with_line(wheel_rows(2), 2, "5,1,1,8,5,,1,0,0,0,0,0,nan,0,0,0"), "w.csv");
  ASSERT_FALSE(steering);
  EXPECT_NE(steering.error().message.find("w.csv:2: steering of wheel 1: 'nan' is not finite"),
            std::string::npos);
  auto bits = parse_wheels_csv(with_line(wheel_rows(2), 2, "5,1,1,65,5,,1,0,0,0,0,0,0,0,0,0"), "w.csv");
  ASSERT_FALSE(bits);
  EXPECT_EQ(bits.error().message, "w.csv:2: counter_bits: '65' is larger than 64");
}

TEST(CorruptRows, TimestampThatDisagreesWithTheStamps) {
  auto samples = parse_wheels_csv(with_line(wheel_rows(2), 2, "6,1,1,8,5,,1,0,0,0,0,0,0,0,0,0"), "w.csv");
  ASSERT_FALSE(samples);
  EXPECT_NE(samples.error().message.find("w.csv:2: timestamp 6 is neither system_ns"), std::string::npos);
}

TEST(CorruptRows, CanRowsWithBadIdsLengthsAndData) {
  const std::string header(kCanHeader);
  const auto parse = [&](const std::string& row) {
    return parse_can_csv(header + row + "\n", "can0/data.csv");
  };
  EXPECT_EQ(parse("1,kernel,800,0,0,0,0,,,,").error().message,
            "can0/data.csv:2: id: '800' does not fit 11 bits");
  EXPECT_EQ(parse("1,kernel,123,0,0,0,9,000000000000000000,,,").error().message,
            "can0/data.csv:2: length: '9' is larger than 8");
  EXPECT_EQ(parse("1,kernel,123,0,1,0,9,000000000000000000,,,").error().message,
            "can0/data.csv:2: length: 9 is not a CAN FD length");
  EXPECT_EQ(parse("1,kernel,123,0,0,0,2,ABC,,,").error().message,
            "can0/data.csv:2: data: expected 4 hex digits for length 2, found 3");
  EXPECT_EQ(parse("1,kernel,123,0,0,0,2,ABXY,,,").error().message,
            "can0/data.csv:2: data byte 1: 'XY' is not an integer");
  EXPECT_EQ(parse("1,sometimes,123,0,0,0,0,,,,").error().message,
            "can0/data.csv:2: stamp_source: 'sometimes' is not hardware, kernel or user");
  EXPECT_EQ(parse("1,kernel,123,0,0,2,0,,,,").error().message, "can0/data.csv:2: remote: '2' is not 0 or 1");
  EXPECT_EQ(parse("1,kernel,123,0,0,0,0,,5,,").error().message,
            "can0/data.csv:2: adapter_ticks_per_second: empty field");
  EXPECT_TRUE(parse("1,kernel,123,0,0,0,0,,,,"));
}

TEST(CorruptRows, CameraStampsRowsAndAMissingStampsRow) {
  mocks::testing::TempFolder temp;
  const fs::path root = temp.path() / "rec";
  auto writer = RecordingWriter::create(root);
  ASSERT_TRUE(writer);
  ASSERT_TRUE(writer->write_calibration(testing::raw_calibration(16, 8)));
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(writer->write_stereo_frame(testing::stereo_frame(i, 16, 8)));

  const fs::path stamps = root / "cam1" / "stamps.csv";
  const std::string original = dataset::read_text_file(stamps).value();
  std::string zero_rate_text = original;
  const std::size_t third_row = zero_rate_text.find('\n', zero_rate_text.find('\n') + 1) + 1;
  zero_rate_text.replace(zero_rate_text.find(",125000000,", third_row), 11, ",0,");
  mocks::testing::write_file(stamps, zero_rate_text);
  auto zero_rate = RecordingReader::open(root)->stereo();
  ASSERT_FALSE(zero_rate);
  EXPECT_NE(zero_rate.error().message.find("cam1/stamps.csv:3: ticks_per_second: must not be 0"),
            std::string::npos)
      << zero_rate.error().message;

  const std::size_t last_row = original.rfind('\n', original.size() - 2) + 1;
  mocks::testing::write_file(stamps, original.substr(0, last_row));
  auto missing = RecordingReader::open(root)->stereo();
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("cam1/stamps.csv: no row for the image at"), std::string::npos)
      << missing.error().message;
}

TEST(CorruptRows, ACutOffLastRowIsReportedWithItsLine) {
  std::string text = wheel_rows(3);
  text.resize(text.size() - 9);  // a process killed in the middle of writing by something other than us
  auto samples = parse_wheels_csv(text, "w.csv");
  ASSERT_FALSE(samples);
  EXPECT_NE(samples.error().message.find("w.csv:4:"), std::string::npos) << samples.error().message;
}

TEST(CorruptRows, SensorYamlWrittenByTheRecorderReadsBackAndRejectsEdits) {
  const auto calibration = testing::raw_calibration(752, 480);
  std::string yaml = format_asl_camera_yaml(calibration.left, calibration.body_from_left, false, "cam0");
  ASSERT_TRUE(dataset::parse_asl_camera_yaml(yaml, "sensor.yaml")) << yaml;
  yaml.replace(yaml.find("resolution: [752"), 16, "resolution: [-5");
  auto broken = dataset::parse_asl_camera_yaml(yaml, "sensor.yaml");
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().message.find("resolution: expected two positive whole numbers"),
            std::string::npos);
}

}  // namespace
}  // namespace ravon::mocks::recording
