#pragma once
// A child process for a test: started with its stdout on a pipe, stopped (SIGTERM, then SIGKILL) when the
// handle goes, so a failing test never leaves it behind. The child also dies with the test process.
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace ravon::aravis::testing {

class ChildProcess {
 public:
  ChildProcess() = default;
  ~ChildProcess() { stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;

  // Starts `argv` and waits up to `timeout` for a stdout line equal to `ready_line`. On failure the
  // returned process is not running and `output()` holds what it printed.
  static ChildProcess start(const std::vector<std::string>& argv, const std::string& ready_line,
                            std::chrono::milliseconds timeout);

  bool running() const { return pid_ > 0; }
  const std::string& output() const { return output_; }
  void kill_hard();  // SIGKILL, as a crash or a pulled cable would
  void stop();

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string output_;
};

}  // namespace ravon::aravis::testing
