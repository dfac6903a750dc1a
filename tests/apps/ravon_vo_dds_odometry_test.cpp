// ravon-vo with its wheel odometry from another process over DDS (--odometry-dds): ravon-odom-node plays the
// simulated track's encoder DSP on a topic of this test's own; ravon-vo takes most frames' priors from it and
// ends where the same run with the in-process DSP ends.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

pid_t spawn(const std::vector<std::string>& arguments, const fs::path& log) {
  const pid_t child = fork();
  if (child == 0) {
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return child;
}

int wait_exit(pid_t child) {
  int status = 0;
  if (waitpid(child, &status, 0) != child || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

TEST(RavonVoDdsOdometry, PriorsFromAnotherProcessGiveTheInProcessTrajectory) {
  setenv("CYCLONEDDS_URI", "file://" RAVON_SOURCE_DIR "/drivers/dds/config/loopback.xml", 1);
  const fs::path out = fs::temp_directory_path() / ("ravon_vo_dds_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string topic = "/ravon_vo_dds_test_" + std::to_string(getpid()) + "/odom";

  const pid_t local =
      spawn({RAVON_VO_BINARY, "--sim", "track20", "--no-display", "--output", (out / "local").string()},
            out / "local.log");
  ASSERT_EQ(wait_exit(local), 0) << lines_of(out / "local.log").size() << " log lines in "
                                 << out / "local.log";

  const pid_t node =
      spawn({RAVON_ODOM_NODE_BINARY, "--source", "sim", "--scenario", "track20", "--topic", topic},
            out / "node.log");
  const pid_t remote = spawn({RAVON_VO_BINARY, "--sim", "track20", "--no-display", "--odometry-dds", topic,
                              "--output", (out / "remote").string()},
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

}  // namespace
