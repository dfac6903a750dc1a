#pragma once
// A child process for a test: it shares the test's stdout and stderr, dies with the test process
// (PR_SET_PDEATHSIG), and is stopped (SIGTERM, then SIGKILL) when the handle goes, so a failing test
// never leaves it behind.
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace ravon::dds_testing {

class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool running() const { return pid_ > 0; }
  void kill_hard();  // SIGKILL, as a crash or a pulled cable would
  // SIGTERM, as Ctrl-C would; waits up to `timeout`, then SIGKILL. The exit code, if it exited by itself.
  std::optional<int> stop(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  // Waits up to `timeout` for it to exit by itself (then SIGKILL): its exit code, if it exited so.
  std::optional<int> wait(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
};

}  // namespace ravon::dds_testing
