#include "plots/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "plots/text_file.hpp"

namespace ravon::plots {
namespace {

std::atomic<bool> missing{false};

class OwnedFd {
 public:
  explicit OwnedFd(int fd) : fd_(fd) {}
  ~OwnedFd() { reset(); }
  OwnedFd(const OwnedFd&) = delete;
  OwnedFd& operator=(const OwnedFd&) = delete;
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
};

class SpawnActions {
 public:
  SpawnActions() { posix_spawn_file_actions_init(&actions_); }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions_); }
  SpawnActions(const SpawnActions&) = delete;
  SpawnActions& operator=(const SpawnActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_{};
};

std::string read_all(int fd) {
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n > 0) {
      text.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      return text;
    }
  }
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

hal::Status spawn_error(const std::filesystem::path& script_file, int error) {
  return hal::make_error(hal::ErrorCode::kIo,
                         "cannot run gnuplot on " + script_file.string() + ": " + std::strerror(error));
}

}  // namespace

hal::Status render(const std::filesystem::path& script_file, std::string_view script) {
  if (auto written = write_text_file(script_file, script); !written) return written;
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return spawn_error(script_file, errno);
  OwnedFd read_end(pipe_fds[0]), write_end(pipe_fds[1]);
  SpawnActions actions;
  posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(actions.get(), write_end.get(), STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(actions.get(), write_end.get(), STDERR_FILENO);
  const std::filesystem::path folder = script_file.parent_path();
  if (!folder.empty()) posix_spawn_file_actions_addchdir_np(actions.get(), folder.c_str());
  std::string program = "gnuplot", script_name = script_file.filename().string();
  std::vector<char*> argv{program.data(), script_name.data(), nullptr};
  pid_t pid = -1;
  if (const int error = ::posix_spawnp(&pid, program.c_str(), actions.get(), nullptr, argv.data(), environ);
      error != 0) {
    if (error != ENOENT) return spawn_error(script_file, error);
    if (!missing.exchange(true)) {
      spdlog::warn(
          "gnuplot is not on PATH, so no plot is drawn as PNG; each plot's CSV and gnuplot script are "
          "written "
          "all the same (first {}). Install gnuplot (Debian: gnuplot-nox) and run `gnuplot NAME.gp` in the "
          "plot's folder.",
          script_file.string());
    }
    return {};
  }
  write_end.reset();  // the child holds its copy; reading ends when the child exits
  const std::string output = read_all(read_end.get());
  const int status = wait_for(pid);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                            : "signal " + std::to_string(WTERMSIG(status));
  return hal::make_error(hal::ErrorCode::kIo,
                         "gnuplot failed on " + script_file.string() + " (" + how + "): " + output);
}

bool gnuplot_missing() {
  return missing.load();
}

}  // namespace ravon::plots
