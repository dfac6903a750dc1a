// `ravon-eval --plot DIR` as a program: with gnuplot, four PNGs; with a PATH that lacks gnuplot, the CSVs and
// scripts, one notice, and a normal exit.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "plot_test_support.hpp"
#include "plots/text_file.hpp"

namespace ravon::plots {
namespace {

using testing::ScratchFolder;

struct Finished {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs ravon-eval with `args` and PATH set to `path`; its output goes through a file in `folder`.
Finished run_eval(const std::vector<std::string>& args, const std::string& path,
                  const std::filesystem::path& folder) {
  std::vector<std::string> argv_text{RAVON_EVAL_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::string path_entry = "PATH=" + path;
  std::vector<char*> envp{path_entry.data(), nullptr};
  const std::string log = (folder / "ravon-eval.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  Finished finished;
  if (spawned != 0) return finished;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  finished.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  finished.output = testing::read_text(log);
  return finished;
}

// A 30 s drive in TUM files, the estimate's heading off by a growing angle.
void write_tum_pair(const std::filesystem::path& folder) {
  std::string truth, estimate;
  for (int i = 0; i <= 300; ++i) {
    const double t = 0.1 * i, yaw = 0.02 * i, error = 0.0005 * i;
    char line[160];
    std::snprintf(line, sizeof line, "%.3f %.4f %.4f 0 0 0 %.6f %.6f\n", t, 10 * std::sin(yaw),
                  10 * (1 - std::cos(yaw)), std::sin(yaw / 2), std::cos(yaw / 2));
    truth += line;
    std::snprintf(line, sizeof line, "%.3f %.4f %.4f 0 0 0 %.6f %.6f\n", t, 10.2 * std::sin(yaw),
                  10.1 * (1 - std::cos(yaw)), std::sin((yaw + error) / 2), std::cos((yaw + error) / 2));
    estimate += line;
  }
  ASSERT_TRUE(write_text_file(folder / "truth.tum", truth));
  ASSERT_TRUE(write_text_file(folder / "estimate.tum", estimate));
}

constexpr const char* kPlots[] = {"top_view", "trajectory_error", "errors", "rpe_segments"};

TEST(RavonEvalPlot, WithoutGnuplotOnPathItWritesEveryCsvAndScriptSaysSoOnceAndSucceeds) {
  ScratchFolder folder, no_programs;
  write_tum_pair(folder.path());
  const Finished run =
      run_eval({"--estimate", (folder.path() / "estimate.tum").string(), "--truth",
                (folder.path() / "truth.tum").string(), "--plot", (folder.path() / "plots").string()},
               no_programs.path().string(), folder.path());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const std::string name : kPlots) {
    EXPECT_TRUE(std::filesystem::exists(folder.path() / "plots" / (name + ".csv"))) << name;
    EXPECT_TRUE(std::filesystem::exists(folder.path() / "plots" / (name + ".gp"))) << name;
    EXPECT_FALSE(std::filesystem::exists(folder.path() / "plots" / (name + ".png"))) << name;
  }
  EXPECT_EQ(testing::occurrences(run.output, "gnuplot is not on PATH"), 2)
      << run.output;  // the notice, the summary
  EXPECT_NE(run.output.find("Install gnuplot"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("no PNG: gnuplot is not on PATH"), std::string::npos) << run.output;
}

TEST(RavonEvalPlot, WithGnuplotItDrawsFourPngs) {
  if (!testing::gnuplot_on_path()) GTEST_SKIP() << testing::kNoGnuplot;
  ScratchFolder folder;
  write_tum_pair(folder.path());
  const char* path = std::getenv("PATH");
  const Finished run =
      run_eval({"--estimate", (folder.path() / "estimate.tum").string(), "--truth",
                (folder.path() / "truth.tum").string(), "--plot", (folder.path() / "plots").string()},
               path ? path : "", folder.path());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("plots written to"), std::string::npos) << run.output;
  for (const std::string name : kPlots) {
    EXPECT_GT(testing::png_size(folder.path() / "plots" / (name + ".png")).area(), 0)
        << name << ": " << run.output;
  }
}

}  // namespace
}  // namespace ravon::plots
