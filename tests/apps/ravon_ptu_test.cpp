// ravon-ptu against the emulated pan/tilt unit: ravon-fake-stereo --source sim --dsp-pty serving it beside
// the DSP and the cameras (skips without loopback addresses for the cameras), and the unit's server alone
// in this process (runs everywhere): a move reported and reached, a move beyond the limits refused, a bus
// with no unit, bad arguments.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include "fake_rig.hpp"
#include "fake_stereo/head_pty_server.hpp"

namespace ravon::apps {
namespace {

struct Outcome {
  int status = -1;  // the exit status
  std::string output;
};

Outcome ravon_ptu(const std::string& arguments) {
  Outcome run;
  FILE* pipe = popen((std::string(RAVON_PTU_BINARY) + " " + arguments + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  while (const auto n = std::fread(buffer, 1, sizeof buffer, pipe)) run.output.append(buffer, n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// The angle the "reached" line reports.
std::optional<double> reached_pan(const std::string& output) {
  std::smatch match;
  if (!std::regex_search(output, match, std::regex(R"(reached pan (-?[0-9.]+) deg)"))) return std::nullopt;
  return std::stod(match[1]);
}

// A move to 20 degrees, reached; a move to 60 degrees, beyond the unit's 45, refused.
void expect_moves(const std::string& device) {
  const Outcome move =
      ravon_ptu("--device " + device + " --backend slcan move --pan 20 --tilt 0 --wait-reached");
  ASSERT_EQ(move.status, 0) << move.output;
  EXPECT_NE(move.output.find("position pan 20.00 deg, tilt 0.00 deg: accepted"), std::string::npos)
      << move.output;
  const auto pan = reached_pan(move.output);
  ASSERT_TRUE(pan) << move.output;
  EXPECT_NEAR(*pan, 20.0, 0.1);

  const Outcome status = ravon_ptu("--device " + device + " status");
  ASSERT_EQ(status.status, 0) << status.output;
  EXPECT_TRUE(std::regex_search(status.output, std::regex(R"(pan (19\.9|20\.0)[0-9] deg)"))) << status.output;
  EXPECT_NE(status.output.find(": accepted"), std::string::npos) << "the last command's acknowledgement";

  const Outcome beyond = ravon_ptu("--device " + device + " move --pan 60");
  EXPECT_EQ(beyond.status, 3) << beyond.output;
  EXPECT_NE(beyond.output.find("beyond joint limits"), std::string::npos) << beyond.output;
}

TEST(RavonPtu, MovesTheEmulatedUnitAndReportsItsState) {
  const std::filesystem::path link =
      std::filesystem::temp_directory_path() / ("ravon_ptu_test_" + std::to_string(getpid()));
  auto adapter = mocks::can::SlcanPtyAdapter::create(link);
  ASSERT_TRUE(adapter) << adapter.error().message;
  std::shared_ptr<mocks::can::SlcanPtyAdapter> shared_adapter = std::move(*adapter);
  auto server = fake_stereo::HeadPtyServer::start(
      fake_stereo::ServedHead(1, mocks::sim::HeadConfig{}, 0, 4'000'000'000),
      fake_stereo::WallCycle::of(4'000'000'000, 100'000'000, 100'000'000), shared_adapter);
  ASSERT_TRUE(server) << server.error().message;
  expect_moves(link.string());
  const Outcome velocity = ravon_ptu("--device " + link.string() + " velocity --pan 90");
  EXPECT_EQ(velocity.status, 3) << velocity.output;
  EXPECT_NE(velocity.output.find("rate too high"), std::string::npos) << velocity.output;
  const Outcome stop = ravon_ptu("--device " + link.string() + " stop");
  EXPECT_EQ(stop.status, 0) << stop.output;
  EXPECT_NE(stop.output.find("stop: accepted"), std::string::npos) << stop.output;
}

TEST(RavonPtu, SaysSoWhenNoUnitIsHeard) {
  auto adapter = mocks::can::SlcanPtyAdapter::create(std::nullopt);
  ASSERT_TRUE(adapter) << adapter.error().message;
  const std::string device = (*adapter)->slave_path();
  const Outcome run = ravon_ptu("--device " + device + " --listen 0.5 status");
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("no pan/tilt unit frames on " + device + " in 0.5 s"), std::string::npos)
      << run.output;
}

TEST(RavonPtu, RefusesBadArguments) {
  EXPECT_EQ(ravon_ptu("--device /dev/null move --pan twenty").status, 2);
  EXPECT_EQ(ravon_ptu("--device /dev/null move --pan 400").status, 2) << "beyond the protocol's range";
  EXPECT_EQ(ravon_ptu("move --pan 10").status, 2) << "no bus";
  EXPECT_EQ(ravon_ptu("--device /dev/null --interface can0 status").status, 2) << "two buses";
  EXPECT_EQ(ravon_ptu("--device /dev/null --backend socketcan status").status, 2);
  EXPECT_EQ(ravon_ptu("--device /dev/null").status, 2) << "no subcommand";
}

TEST(RavonPtuBench, MovesTheUnitThatRavonFakeStereoServesBesideTheDsp) {
  const aravis::testing::FakeRigAddresses rig{"127.0.7.1", "127.0.7.2", "PTU-L", "PTU-R"};
  if (auto why = aravis::testing::loopback_unavailable(rig))
    GTEST_SKIP() << "no loopback addresses for the fake cameras: " << *why;
  fake_stereo::SourceOptions source;
  source.kind = "sim";
  source.max_frames = 20;
  const std::filesystem::path link =
      std::filesystem::temp_directory_path() / ("ravon_ptu_bench_" + std::to_string(getpid()));
  aravis::testing::ChildProcess server =
      aravis::testing::serve(rig, source, "both", {"--fps", "10", "--dsp-pty", link.string()});
  ASSERT_TRUE(server.running()) << server.output();
  EXPECT_NE(server.output().find("pan/tilt unit (head profile fixed)"), std::string::npos) << server.output();
  expect_moves(link.string());
}

}  // namespace
}  // namespace ravon::apps
