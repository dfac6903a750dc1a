// ChronyMonitor against real chronyd: a `local stratum 8` server and a client on loopback, both started here
// with -x (the system clock is never touched). The client synchronises, then the server stops and the
// client's health degrades. Label `chrony`.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "timesync/chrony_monitor.hpp"

extern char** environ;

namespace ravon::timesync {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> find_chronyd() {
  std::vector<std::string> folders{"/usr/sbin", "/sbin", "/usr/local/sbin"};
  if (const char* path = std::getenv("PATH")) {
    std::string all(path);
    for (std::size_t start = 0; start <= all.size();) {
      const std::size_t colon = std::min(all.find(':', start), all.size());
      folders.push_back(all.substr(start, colon - start));
      start = colon + 1;
    }
  }
  for (const std::string& folder : folders) {
    const std::string candidate = folder + "/chronyd";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

// A UDP port that is free now (the kernel's choice); chronyd binds it a moment later.
int free_udp_port() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t length = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  close(fd);
  return ntohs(address.sin_port);
}

// One chronyd in the foreground; stopped (and reaped) when it goes out of scope, whatever the test did.
class Daemon {
 public:
  Daemon(const std::string& chronyd, const fs::path& config, const fs::path& log) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0600);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    std::vector<std::string> args{chronyd, "-x", "-d", "-u", "root", "-f", config.string()};
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, chronyd.c_str(), &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;
  ~Daemon() { stop(); }

  bool running() const { return pid_ > 0; }
  void stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    for (int i = 0; i < 50; ++i) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (fs::temp_directory_path() / "ravon-chrony-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) path_ = pattern;
    chmod(path_.c_str(), 0700);  // chronyd refuses a command-socket folder that others can enter
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  ~TempFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

std::string read_file(const fs::path& path) {
  std::error_code error;
  const auto size = fs::file_size(path, error);
  if (error) return "(cannot read " + path.string() + ")";
  std::string text(size, '\0');
  std::ifstream(path).read(text.data(), static_cast<std::streamsize>(size));
  return text;
}

// Checks until `done` holds or the time runs out; returns the last health.
template <typename Done>
SyncHealth check_until(const ChronyMonitor& monitor, std::chrono::seconds limit, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  SyncHealth health = monitor.check();
  while (!done(health) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    health = monitor.check();
  }
  return health;
}

TEST(ChronyDaemon, ClientSynchronisesToALocalServerAndDegradesWhenItStops) {
  const auto chronyd = find_chronyd();
  if (!chronyd) GTEST_SKIP() << "chronyd is not installed (Debian package chrony); skipping the chrony test";

  TempFolder folder;
  ASSERT_FALSE(folder.path().empty()) << "mkdtemp failed";
  const fs::path& dir = folder.path();
  const int ntp_port = free_udp_port();
  const int server_cmd_port = free_udp_port();
  const int client_cmd_port = free_udp_port();
  ASSERT_NE(ntp_port, server_cmd_port);

  ChronyMonitorConfig config;
  config.port = client_cmd_port;
  config.max_error_s = 0.010;
  config.max_update_age_s = 2.0;  // the client updates every 0.25 s (minpoll -2)
  const ChronyMonitor monitor(config);
  const SyncHealth before = monitor.check();
  EXPECT_EQ(before.state, SyncState::kNoDaemon) << before.message;
  EXPECT_FALSE(before.fusion_allowed());

  write_file(dir / "server.conf",
             "port " + std::to_string(ntp_port) + "\ncmdport " + std::to_string(server_cmd_port) +
                 "\nbindcmdaddress 127.0.0.1\nbindcmdaddress " + (dir / "server.sock").string() +
                 "\nlocal stratum 8\nallow 127.0.0.1\npidfile " + (dir / "server.pid").string() +
                 "\ndriftfile " + (dir / "server.drift").string() + "\n");
  write_file(dir / "client.conf",
             "server 127.0.0.1 port " + std::to_string(ntp_port) +
                 " minpoll -2 maxpoll -2 iburst\nport 0\ncmdport " + std::to_string(client_cmd_port) +
                 "\nbindcmdaddress 127.0.0.1\nbindcmdaddress " + (dir / "client.sock").string() +
                 "\npidfile " + (dir / "client.pid").string() + "\ndriftfile " +
                 (dir / "client.drift").string() + "\n");
  Daemon server(*chronyd, dir / "server.conf", dir / "server.log");
  Daemon client(*chronyd, dir / "client.conf", dir / "client.log");
  ASSERT_TRUE(server.running() && client.running()) << "could not start " << *chronyd;

  const SyncHealth synced = check_until(monitor, std::chrono::seconds(15), [](const SyncHealth& h) {
    return h.state == SyncState::kSynchronised;
  });
  ASSERT_EQ(synced.state, SyncState::kSynchronised) << synced.message << "\nclient log:\n"
                                                    << read_file(dir / "client.log") << "\nserver log:\n"
                                                    << read_file(dir / "server.log");
  ASSERT_TRUE(synced.tracking);
  EXPECT_EQ(synced.tracking->reference_name, "127.0.0.1");
  EXPECT_EQ(synced.tracking->stratum, 9);
  EXPECT_TRUE(synced.fusion_allowed());

  server.stop();
  const SyncHealth lost = check_until(monitor, std::chrono::seconds(10), [](const SyncHealth& h) {
    return h.state != SyncState::kSynchronised;
  });
  EXPECT_EQ(lost.state, SyncState::kStale) << lost.message;
  EXPECT_FALSE(lost.fusion_allowed());

  ChronyMonitorConfig server_config = config;
  server_config.port = server_cmd_port;
  EXPECT_EQ(ChronyMonitor(server_config).check().state, SyncState::kNoDaemon);
}

}  // namespace
}  // namespace ravon::timesync
