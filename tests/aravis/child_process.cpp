#include "child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <thread>
#include <utility>

namespace ravon::aravis::testing {

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)),
      stdout_fd_(std::exchange(other.stdout_fd_, -1)),
      output_(std::move(other.output_)) {}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    stop();
    pid_ = std::exchange(other.pid_, -1);
    stdout_fd_ = std::exchange(other.stdout_fd_, -1);
    output_ = std::move(other.output_);
  }
  return *this;
}

ChildProcess ChildProcess::start(const std::vector<std::string>& argv, const std::string& ready_line,
                                 std::chrono::milliseconds timeout) {
  ChildProcess child;
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return child;
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    dup2(pipe_fds[1], STDOUT_FILENO);
    const int nothing = open("/dev/null", O_RDONLY);
    if (nothing >= 0) dup2(nothing, STDIN_FILENO);
    // Under ThreadSanitizer the child needs the same runtime options as the test (see tsan_options.cpp).
    if (const char* tsan = std::getenv("TSAN_OPTIONS")) {
      const std::string options = std::string(tsan) + ":detect_deadlocks=0";
      setenv("TSAN_OPTIONS", options.c_str(), 1);
    }
    std::vector<char*> args;
    for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  if (pid < 0) {
    close(pipe_fds[0]);
    return child;
  }
  child.pid_ = pid;
  child.stdout_fd_ = pipe_fds[0];
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::string line;
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd descriptor{child.stdout_fd_, POLLIN, 0};
    if (poll(&descriptor, 1, 50) <= 0) continue;
    char c = 0;
    if (read(child.stdout_fd_, &c, 1) != 1) break;  // the child exited
    child.output_ += c;
    if (c != '\n') {
      line += c;
      continue;
    }
    if (line == ready_line) return child;
    line.clear();
  }
  child.stop();
  return child;
}

void ChildProcess::kill_hard() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  if (stdout_fd_ >= 0) close(stdout_fd_);
  stdout_fd_ = -1;
}

void ChildProcess::stop() {
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    for (int i = 0; i < 40 && pid_ > 0; ++i) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) pid_ = -1;
      if (pid_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  kill_hard();
}

}  // namespace ravon::aravis::testing
