#include "timesync/chrony_monitor.hpp"

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <vector>

#include "timesync/system_clock.hpp"

extern char** environ;

namespace ravon::timesync {
namespace {

struct CommandOutput {
  bool started = false;
  bool timed_out = false;
  int exit_code = -1;
  std::string text;
  std::string failure;  // why it could not run
};

// Runs argv with stdout and stderr into one pipe, for at most timeout_ns; kills it when it runs over.
CommandOutput run_command(const std::vector<std::string>& args, std::int64_t timeout_ns) {
  CommandOutput out;
  std::array<int, 2> pipe_fds{};
  if (pipe(pipe_fds.data()) != 0) {
    out.failure = std::string("pipe: ") + std::strerror(errno);
    return out;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  std::vector<char*> argv;
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (spawned != 0) {
    close(pipe_fds[0]);
    out.failure = args[0] + ": " + std::strerror(spawned);
    return out;
  }
  out.started = true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::nanoseconds(timeout_ns);
  std::array<char, 512> buffer{};
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      out.timed_out = true;
      kill(pid, SIGKILL);
      break;
    }
    pollfd fd{pipe_fds[0], POLLIN, 0};
    const int ready = poll(&fd, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t got = read(pipe_fds[0], buffer.data(), buffer.size());
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    out.text.append(buffer.data(), static_cast<std::size_t>(got));
  }
  close(pipe_fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

std::string first_line(const std::string& text) {
  const std::size_t end = text.find('\n');
  return text.substr(0, end);
}

}  // namespace

const char* to_string(SyncState state) {
  switch (state) {
    case SyncState::kSynchronised:
      return "synchronised";
    case SyncState::kOutOfBound:
      return "synchronised, out of bound";
    case SyncState::kStale:
      return "stale";
    case SyncState::kNotSynchronised:
      return "not synchronised";
    case SyncState::kNoDaemon:
      return "no chronyd";
    case SyncState::kError:
      return "error";
  }
  return "unknown";
}

SyncHealth assess(const ChronyTracking& tracking, double now_s, const ChronyMonitorConfig& config) {
  SyncHealth health;
  health.tracking = tracking;
  health.error_bound_s =
      std::abs(tracking.system_offset_s) + tracking.root_delay_s / 2 + tracking.root_dispersion_s;
  health.update_age_s = now_s - tracking.reference_time_s;
  char detail[160];
  std::snprintf(detail, sizeof detail,
                "reference %s, stratum %d, offset %.6f s, max error %.6f s, updated %.1f s ago",
                tracking.reference_name.c_str(), tracking.stratum, tracking.system_offset_s,
                health.error_bound_s, health.update_age_s);
  if (tracking.leap == LeapStatus::kNotSynchronised || tracking.reference_id == 0 || tracking.stratum == 0) {
    health.state = SyncState::kNotSynchronised;
    health.message = "chronyd is not synchronised (no reference yet)";
    return health;
  }
  if (health.update_age_s > config.max_update_age_s) {
    health.state = SyncState::kStale;
    health.message = std::string("no clock update for longer than the allowed age: ") + detail;
  } else if (health.error_bound_s > config.max_error_s) {
    health.state = SyncState::kOutOfBound;
    health.message = std::string("the error bound exceeds the allowed one: ") + detail;
  } else {
    health.state = SyncState::kSynchronised;
    health.message = detail;
  }
  return health;
}

SyncHealth ChronyMonitor::check() const {
  const CommandOutput run = run_command(
      {config_.chronyc, "-c", "-n", "-h", config_.host, "-p", std::to_string(config_.port), "tracking"},
      config_.command_timeout_ns);
  SyncHealth health;
  if (!run.started) {
    health.state = SyncState::kError;
    health.message = "cannot run chronyc: " + run.failure;
    return health;
  }
  if (run.timed_out) {
    health.state = SyncState::kError;
    health.message = "chronyc gave no answer within the command timeout";
    return health;
  }
  if (run.exit_code != 0) {
    // chronyc prints "506 Cannot talk to daemon" when nothing answers on the command port.
    const bool no_daemon = run.text.find("Cannot talk to daemon") != std::string::npos;
    health.state = no_daemon ? SyncState::kNoDaemon : SyncState::kError;
    health.message = "chronyc (" + config_.host + ":" + std::to_string(config_.port) + ") exited with " +
                     std::to_string(run.exit_code) + ": " + first_line(run.text);
    return health;
  }
  auto tracking = parse_chrony_tracking(first_line(run.text));
  if (!tracking) {
    health.state = SyncState::kError;
    health.message = tracking.error().message;
    return health;
  }
  return assess(*tracking, static_cast<double>(system_now().ns) * 1e-9, config_);
}

}  // namespace ravon::timesync
