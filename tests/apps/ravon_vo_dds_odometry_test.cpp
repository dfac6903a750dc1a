// ravon-vo with its wheel odometry from another process over DDS (--odometry-dds): ravon-odom-node plays the
// simulated track's encoder DSP on a topic of this test's own; ravon-vo takes most frames' priors from it and
// ends where the same run with the in-process DSP ends, with the same receive-to-pose latency.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "test_support/logged_child.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The position of a TUM row (t x y z qx qy qz qw).
std::array<double, 3> position_of(const std::string& row) {
  std::istringstream in(row);
  double t = 0;
  std::array<double, 3> p{};
  in >> t >> p[0] >> p[1] >> p[2];
  return p;
}

int wait_exit(pid_t child) {
  int status = 0;
  if (waitpid(child, &status, 0) != child || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

// The p50 of the summary's "latency receive -> pose: p50 X ms, ..." line, in ms; -1 without one.
double receive_to_pose_p50_ms(const fs::path& log) {
  constexpr std::string_view kPrefix = "latency receive -> pose: p50 ";
  for (const std::string& line : lines_of(log)) {
    if (line.starts_with(kPrefix)) return std::stod(line.substr(kPrefix.size()));
  }
  return -1;
}

TEST(RavonVoDdsOdometry, PriorsFromAnotherProcessGiveTheInProcessTrajectory) {
  setenv("CYCLONEDDS_URI", "file://" RAVON_SOURCE_DIR "/drivers/dds/config/loopback.xml", 1);
  const fs::path out = fs::temp_directory_path() / ("ravon_vo_dds_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string topic = "/ravon_vo_dds_test_" + std::to_string(getpid()) + "/odom";

  const pid_t local = ravon::test_support::spawn_logged(
      {RAVON_VO_BINARY, "--sim", "track20", "--no-display", "--output", (out / "local").string()},
      out / "local.log");
  ASSERT_EQ(wait_exit(local), 0) << lines_of(out / "local.log").size() << " log lines in "
                                 << out / "local.log";

  const pid_t node = ravon::test_support::spawn_logged(
      {RAVON_ODOM_NODE_BINARY, "--source", "sim", "--scenario", "track20", "--topic", topic},
      out / "node.log");
  const pid_t remote =
      ravon::test_support::spawn_logged({RAVON_VO_BINARY, "--sim", "track20", "--no-display",
                                         "--odometry-dds", topic, "--output", (out / "remote").string()},
                                        out / "remote.log");
  const int remote_exit = wait_exit(remote);
  kill(node, SIGTERM);
  wait_exit(node);
  ASSERT_EQ(remote_exit, 0) << "see " << out / "remote.log";

  const std::vector<std::string> local_poses = lines_of(out / "local" / "trajectory.tum");
  const std::vector<std::string> remote_poses = lines_of(out / "remote" / "trajectory.tum");
  const std::vector<std::string> remote_wheels = lines_of(out / "remote" / "wheels.tum");
  ASSERT_FALSE(local_poses.empty());
  ASSERT_EQ(remote_poses.size(), local_poses.size());
  // DDS discovery takes a moment and the node's first samples are gone by then (volatile durability); the
  // frames after that have their priors from the node.
  EXPECT_GE(remote_wheels.size(), local_poses.size() / 2) << "most frames must have a prior from DDS";

  const auto a = position_of(local_poses.back());
  const auto b = position_of(remote_poses.back());
  const double apart = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  EXPECT_LT(apart, 0.02) << "the end points of the local and the remote-odometry run differ by " << apart
                         << " m";
  fs::remove_all(out);
}

// Issue 21, defect 5: the simulated world ran ahead of the node's real-time odometry and its frames waited
// for it in the queues, about 1 s of receive-to-pose latency. Played in real time, they are in step with it.
TEST(RavonVoDdsOdometry, OdometryFromAnotherProcessAddsNoReceiveToPoseLatency) {
  setenv("CYCLONEDDS_URI", "file://" RAVON_SOURCE_DIR "/drivers/dds/config/loopback.xml", 1);
  const fs::path out = fs::temp_directory_path() / ("ravon_vo_dds_latency_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string topic = "/ravon_vo_dds_latency_test_" + std::to_string(getpid()) + "/odom";
  const std::vector<std::string> vo = {RAVON_VO_BINARY, "--sim",        "track20", "--no-display",
                                       "--no-publish",  "--max-frames", "40"};
  const auto with = [&vo](std::vector<std::string> more) {
    more.insert(more.begin(), vo.begin(), vo.end());
    return more;
  };

  // The same bench with the odometry in process, played in real time too.
  const pid_t local = ravon::test_support::spawn_logged(
      with({"--real-time", "--output", (out / "local").string()}), out / "local.log");
  ASSERT_EQ(wait_exit(local), 0) << "see " << out / "local.log";

  // The node starts its drive when ravon-vo subscribes: ravon-vo's frames would be ahead of it from the
  // start.
  const pid_t node =
      ravon::test_support::spawn_logged({RAVON_ODOM_NODE_BINARY, "--source", "sim", "--scenario", "track20",
                                         "--topic", topic, "--wait-for-subscriber", "10"},
                                        out / "node.log");
  const pid_t remote = ravon::test_support::spawn_logged(
      with({"--odometry-dds", topic, "--output", (out / "remote").string()}), out / "remote.log");
  const int remote_exit = wait_exit(remote);
  kill(node, SIGTERM);
  wait_exit(node);
  ASSERT_EQ(remote_exit, 0) << "see " << out / "remote.log";

  const double local_ms = receive_to_pose_p50_ms(out / "local.log");
  const double remote_ms = receive_to_pose_p50_ms(out / "remote.log");
  ASSERT_GT(local_ms, 0) << "see " << out / "local.log";
  ASSERT_GT(remote_ms, 0) << "see " << out / "remote.log";
  std::printf("receive-to-pose p50: %.1f ms with the odometry over DDS, %.1f ms in process\n", remote_ms,
              local_ms);
  // The bar is 5 ms. On a shared two-core VM the p50 of the very same in-process run moves by up to 15 ms
  // from run to run (22 to 47 ms measured), hence 20 ms on top; the defect was about 1000 ms.
  constexpr double kBarMs = 5, kLoadToleranceMs = 20;
  EXPECT_LE(std::abs(remote_ms - local_ms), kBarMs + kLoadToleranceMs)
      << "receive-to-pose p50: " << remote_ms << " ms with the odometry over DDS, " << local_ms
      << " ms in process";
  fs::remove_all(out);
}

}  // namespace
