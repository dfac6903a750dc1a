// ravon-odom on a recording: a straight drive's DSP frames in can0/data.csv, the printed odometry out.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/can/dsp_protocol.hpp"
#include "mocks/recording/recording_csv.hpp"

namespace fs = std::filesystem;

namespace {

std::string run_and_capture(const std::string& command, int& status) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return output;
  char buffer[4096];
  while (const auto n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  status = pclose(pipe);
  return output;
}

class RecordingFolder {
 public:
  RecordingFolder() : root_(fs::temp_directory_path() / ("ravon-odom-test-" + std::to_string(::getpid()))) {
    fs::create_directories(root_ / "can0");
  }
  ~RecordingFolder() { fs::remove_all(root_); }
  const fs::path& root() const { return root_; }

 private:
  fs::path root_;
};

}  // namespace

TEST(RavonOdom, PrintsTheOdometryOfARecording) {
  RecordingFolder recording;
  constexpr double kRadius = 0.3, kTicksPerRev = 1000;
  constexpr int kSamples = 300;
  constexpr std::int64_t kTicksPerSample = 8;
  std::string csv(ravon::mocks::recording::kCanHeader);
  for (int i = 0; i < kSamples; ++i) {
    ravon::hal::WheelSample sample;
    sample.sequence = static_cast<std::uint32_t>(i);
    sample.ticks.fill(kTicksPerSample * i);
    sample.stamps.device = {.ticks = 10'000ULL * static_cast<std::uint64_t>(i) + 5,
                            .ticks_per_second = 1'000'000,
                            .counter_bits = 32};
    auto frames = ravon::drivers::can::dsp::encode_sample(sample);
    for (std::size_t f = 0; f < frames.size(); ++f) {
      frames[f].received.ns =
          1'700'000'000'000'000'000 + 10'000'000LL * i + 200'000 * static_cast<std::int64_t>(f);
      frames[f].stamp_source = ravon::hal::StampSource::kKernel;
      ravon::mocks::recording::format_can_row(frames[f], csv);
    }
  }
  std::ofstream(recording.root() / "can0" / "data.csv") << csv;

  int status = -1;
  const std::string output =
      run_and_capture(std::string(RAVON_ODOM_BINARY) + " --recording " + recording.root().string() +
                          " --steering skid --wheel-radius 0.3 --ticks-per-rev 1000 --every 1",
                      status);
  ASSERT_EQ(status, 0) << output;
  std::istringstream lines(output);
  std::string line, last_pose, health;
  while (std::getline(lines, line)) {
    if (line.rfind("# health", 0) == 0) health = line;
    if (!line.empty() && line[0] != '#') last_pose = line;
  }
  ASSERT_FALSE(last_pose.empty()) << output;
  std::istringstream pose(last_pose);
  unsigned sequence = 0;
  unsigned long long dsp_us = 0;
  long long host_ns = 0;
  double x = 0, y = 0, yaw = 0;
  pose >> sequence >> dsp_us >> host_ns >> x >> y >> yaw;
  EXPECT_EQ(sequence, kSamples - 1U);
  EXPECT_EQ(dsp_us, 10'000ULL * (kSamples - 1) + 5);
  EXPECT_EQ(host_ns, 1'700'000'000'000'000'000 + 10'000'000LL * (kSamples - 1));
  const double metres = kTicksPerSample * (kSamples - 1) * 2 * std::numbers::pi * kRadius / kTicksPerRev;
  EXPECT_NEAR(x, metres, 1e-3);
  EXPECT_NEAR(y, 0.0, 1e-4);
  EXPECT_NE(health.find("samples 300"), std::string::npos) << health;
}

TEST(RavonOdom, SaysWhatIsWrongWithABadGeometry) {
  int status = -1;
  const auto output = run_and_capture(
      std::string(RAVON_ODOM_BINARY) + " --recording /nonexistent --wheelbase -2 2>&1", status);
  EXPECT_NE(status, 0);
  EXPECT_NE(output.find("wheelbase_m"), std::string::npos) << output;
}
