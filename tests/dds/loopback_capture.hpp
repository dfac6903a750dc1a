#pragma once
// Every packet on the loopback interface, as tcpdump -i lo would see them: a raw packet socket
// (AF_PACKET), which needs CAP_NET_RAW.
#include <arpa/inet.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ravon::dds_testing {

struct CaptureResult {
  std::size_t packets = 0;
  std::size_t containing = 0;  // packets in which the searched bytes appear
};

class LoopbackCapture {
 public:
  // The capture, or why there is none (in `why`).
  static std::optional<LoopbackCapture> open(std::string& why) {
    const int fd = socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd < 0) {
      why = std::string("a raw packet socket: ") + std::strerror(errno) + " (it needs CAP_NET_RAW)";
      return std::nullopt;
    }
    LoopbackCapture capture(fd);
    sockaddr_ll address{};
    address.sll_family = AF_PACKET;
    address.sll_protocol = htons(ETH_P_ALL);
    address.sll_ifindex = static_cast<int>(if_nametoindex("lo"));
    timeval timeout{0, 100'000};
    if (address.sll_ifindex == 0 ||
        bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0 ||
        setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout) != 0) {
      why = std::string("binding the raw socket to lo: ") + std::strerror(errno);
      return std::nullopt;
    }
    return capture;
  }

  LoopbackCapture(LoopbackCapture&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  LoopbackCapture& operator=(LoopbackCapture&&) = delete;
  ~LoopbackCapture() {
    if (fd_ >= 0) close(fd_);
  }

  // Captures for `duration` and counts the packets that carry `needle`. What the socket queued before the
  // call is dropped first.
  CaptureResult search(std::chrono::milliseconds duration, std::string_view needle) const {
    CaptureResult result;
    std::vector<char> packet(65536);
    while (recv(fd_, packet.data(), packet.size(), MSG_DONTWAIT) > 0) {
    }
    const auto deadline = std::chrono::steady_clock::now() + duration;
    while (std::chrono::steady_clock::now() < deadline) {
      const ssize_t n = recv(fd_, packet.data(), packet.size(), 0);
      if (n <= 0) continue;
      ++result.packets;
      if (std::string_view(packet.data(), static_cast<std::size_t>(n)).find(needle) != std::string_view::npos)
        ++result.containing;
    }
    return result;
  }

 private:
  explicit LoopbackCapture(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace ravon::dds_testing
