#include "fake_stereo/loopback_address.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstring>

namespace ravon::fake_stereo {

bool address_on_an_interface(const std::string& address) {
  in_addr wanted{};
  if (inet_pton(AF_INET, address.c_str(), &wanted) != 1) return false;
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return false;
  bool found = false;
  for (const ifaddrs* entry = list; entry != nullptr && !found; entry = entry->ifa_next) {
    if (entry->ifa_addr == nullptr || entry->ifa_addr->sa_family != AF_INET) continue;
    sockaddr_in inet{};
    std::memcpy(&inet, entry->ifa_addr, sizeof(inet));
    found = inet.sin_addr.s_addr == wanted.s_addr;
  }
  freeifaddrs(list);
  return found;
}

hal::Status ensure_local_address(const std::string& address) {
  in_addr parsed{};
  if (inet_pton(AF_INET, address.c_str(), &parsed) != 1) {
    return hal::make_error(hal::ErrorCode::kConfig, "'" + address + "' is not an IPv4 address");
  }
  if (address_on_an_interface(address)) return {};
  const std::string hint = "add it as root with: ip addr add " + address + "/8 dev lo";
  if ((ntohl(parsed.s_addr) >> 24) != 127) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "address " + address + " is on no interface of this host");
  }
  if (geteuid() != 0) {
    return hal::make_error(hal::ErrorCode::kConfig, "address " + address + " is not on lo; " + hint);
  }
  const std::string prefix = address + "/8";
  const pid_t child = fork();
  if (child == 0) {
    std::array<const char*, 7> argv{"ip", "addr", "add", prefix.c_str(), "dev", "lo", nullptr};
    execvp("ip", const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  int status = 0;
  if (child > 0) waitpid(child, &status, 0);
  // Another process may have added it at the same time: what counts is that it is there now.
  if (address_on_an_interface(address)) return {};
  return hal::make_error(hal::ErrorCode::kIo, "could not add " + address + " to lo (ip exit status " +
                                                  std::to_string(WEXITSTATUS(status)) + "); " + hint);
}

}  // namespace ravon::fake_stereo
