// ravon-vo stopped by SIGTERM (and Ctrl-C's SIGINT) while it runs: it exits 0 and leaves every file complete,
// one trajectory row per CSV row, the last row whole.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace std::chrono_literals;

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class Stopped : public ::testing::TestWithParam<int> {};

TEST_P(Stopped, RavonVoFlushesEveryFileCompletely) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() /
      ("ravon_vo_signal_" + std::to_string(getpid()) + "_" + std::to_string(GetParam()));
  std::filesystem::remove_all(out);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string folder = out.string();
    execl(RAVON_VO_BINARY, RAVON_VO_BINARY, "--sim", "track20", "--no-display", "--output", folder.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Stop it once it wrote a few frames, well before the drive's end.
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (std::chrono::steady_clock::now() < deadline && lines_of(out / "frames.csv").size() < 12) {
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_EQ(kill(child, GetParam()), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0);

  const std::vector<std::string> csv = lines_of(out / "frames.csv");
  const std::vector<std::string> tum = lines_of(out / "trajectory.tum");
  const std::vector<std::string> kitti = lines_of(out / "trajectory_vehicle.kitti");
  const std::vector<std::string> wheels = lines_of(out / "wheels.tum");
  ASSERT_GE(csv.size(), 12u);
  EXPECT_LT(csv.size(), 157u) << "the run was not stopped early: the test proves nothing";
  const std::size_t frames = csv.size() - 1;  // the header
  const std::size_t tum_header = 2;           // the frame, and the columns
  EXPECT_EQ(tum.size(), tum_header + frames);
  EXPECT_EQ(kitti.size(), frames);
  EXPECT_GE(wheels.size() + 1, tum_header + frames)
      << "the wheel trajectory leaves out only the frames without a delta";
  const auto columns = [](const std::string& line) { return std::count(line.begin(), line.end(), ','); };
  EXPECT_EQ(columns(csv.back()), columns(csv.front())) << "the last CSV row is cut: " << csv.back();
  std::ifstream raw(out / "frames.csv", std::ios::binary);
  raw.seekg(-1, std::ios::end);
  EXPECT_EQ(raw.get(), '\n') << "the CSV ends inside a row";
  std::filesystem::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(SigtermAndSigint, Stopped, ::testing::Values(SIGTERM, SIGINT));

}  // namespace
