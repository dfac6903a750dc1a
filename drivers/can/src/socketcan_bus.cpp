#include "drivers/can/socketcan_bus.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <linux/errqueue.h>
#include <linux/net_tstamp.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "errno_text.hpp"
#include "host_clock.hpp"

namespace ravon::drivers::can {
namespace {

std::int64_t to_ns(const timespec& stamp) {
  return static_cast<std::int64_t>(stamp.tv_sec) * 1'000'000'000 + stamp.tv_nsec;
}

template <typename T>
bool set_option(int socket, int level, int name, const T& value) {
  return ::setsockopt(socket, level, name, &value, sizeof value) == 0;
}

}  // namespace

SocketCanBus::SocketCanBus(SocketCanConfig config) : config_(std::move(config)) {}

SocketCanBus::~SocketCanBus() {
  stop();
}

hal::Status SocketCanBus::start() {
  std::scoped_lock lock(receive_mutex_, send_mutex_);
  if (auto opened = open_socket(); !opened) return opened;
  running_ = true;
  return {};
}

void SocketCanBus::stop() {
  running_ = false;
  std::scoped_lock lock(receive_mutex_, send_mutex_);
  socket_.reset();
  state_ = hal::BusState::kDown;
}

// Called with both mutexes held.
hal::Status SocketCanBus::open_socket() {
  const auto fail = [this](hal::ErrorCode code, const std::string& what) {
    return hal::make_error(code, errno_text("SocketCAN " + config_.interface + ": " + what));
  };
  FileDescriptor fd(::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW));
  if (!fd.valid()) return fail(hal::ErrorCode::kIo, "socket(PF_CAN) (no kernel CAN support?)");
  const unsigned index = if_nametoindex(config_.interface.c_str());
  if (index == 0) return fail(hal::ErrorCode::kDisconnected, "no such interface");

  std::vector<can_filter> filters;
  for (const auto& filter : config_.filters) {
    const canid_t flag = filter.extended ? CAN_EFF_FLAG : 0;
    filters.push_back({.can_id = filter.id | flag, .can_mask = filter.mask | CAN_EFF_FLAG | CAN_RTR_FLAG});
  }
  if (!filters.empty() && ::setsockopt(fd.get(), SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(),
                                       static_cast<socklen_t>(filters.size() * sizeof(can_filter))) != 0) {
    return fail(hal::ErrorCode::kConfig, "CAN_RAW_FILTER");
  }
  const can_err_mask_t error_mask = config_.error_frames ? CAN_ERR_MASK : 0;
  if (!set_option(fd.get(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, error_mask))
    return fail(hal::ErrorCode::kConfig, "CAN_RAW_ERR_FILTER");

  ifreq request{};
  std::strncpy(request.ifr_name, config_.interface.c_str(), IFNAMSIZ - 1);
  const bool fd_capable = ::ioctl(fd.get(), SIOCGIFMTU, &request) == 0 && request.ifr_mtu == CANFD_MTU;
  const bool use_fd = config_.fd && fd_capable && set_option(fd.get(), SOL_CAN_RAW, CAN_RAW_FD_FRAMES, 1);

  const int stamping = SOF_TIMESTAMPING_RX_HARDWARE | SOF_TIMESTAMPING_RAW_HARDWARE |
                       SOF_TIMESTAMPING_RX_SOFTWARE | SOF_TIMESTAMPING_SOFTWARE;
  if (!set_option(fd.get(), SOL_SOCKET, SO_TIMESTAMPING, stamping))
    return fail(hal::ErrorCode::kConfig, "SO_TIMESTAMPING");
  if (!set_option(fd.get(), SOL_SOCKET, SO_RXQ_OVFL, 1)) return fail(hal::ErrorCode::kConfig, "SO_RXQ_OVFL");
  if (config_.receive_buffer_bytes > 0 &&
      !set_option(fd.get(), SOL_SOCKET, SO_RCVBUF, config_.receive_buffer_bytes)) {
    return fail(hal::ErrorCode::kConfig, "SO_RCVBUF");
  }

  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    return fail(hal::ErrorCode::kIo, "bind");
  }
  socket_ = std::move(fd);
  interface_index_ = index;
  fd_enabled_ = use_fd;
  state_ = interface_up() ? hal::BusState::kErrorActive : hal::BusState::kDown;
  return {};
}

bool SocketCanBus::interface_up() const {
  ifreq request{};
  std::strncpy(request.ifr_name, config_.interface.c_str(), IFNAMSIZ - 1);
  return socket_.valid() && ::ioctl(socket_.get(), SIOCGIFFLAGS, &request) == 0 &&
         (request.ifr_flags & IFF_UP) != 0;
}

hal::Status SocketCanBus::wait_for_interface(std::chrono::milliseconds timeout) {
  const unsigned index = if_nametoindex(config_.interface.c_str());
  if (index != 0 && index != interface_index_) {
    std::scoped_lock lock(send_mutex_);
    if (auto reopened = open_socket(); !reopened) return reopened;
  }
  if (index != 0 && interface_up()) {
    state_ = hal::BusState::kErrorActive;
    ++recoveries_;
    return {};
  }
  std::this_thread::sleep_for(timeout);
  return hal::make_error(hal::ErrorCode::kDisconnected,
                         "SocketCAN " + config_.interface + ": interface is down");
}

void SocketCanBus::apply_error_frame(std::uint32_t can_id, const std::uint8_t* data) {
  ++errors_;
  if ((can_id & CAN_ERR_BUSOFF) != 0) {
    state_ = hal::BusState::kBusOff;
  } else if ((can_id & CAN_ERR_RESTARTED) != 0) {
    state_ = hal::BusState::kErrorActive;
    ++recoveries_;
  } else if ((can_id & CAN_ERR_CRTL) != 0) {
    if ((data[1] & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) {
      state_ = hal::BusState::kErrorPassive;
    } else if ((data[1] & CAN_ERR_CRTL_ACTIVE) != 0) {
      state_ = hal::BusState::kErrorActive;
    }
  }
}

hal::Result<hal::CanFrame> SocketCanBus::receive(std::chrono::milliseconds timeout) {
  std::scoped_lock lock(receive_mutex_);
  if (!running_)
    return hal::make_error(hal::ErrorCode::kStopped, "SocketCAN " + config_.interface + ": not started");
  if (state_ == hal::BusState::kDown) {
    if (auto back = wait_for_interface(timeout); !back) return tl::unexpected(back.error());
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd pfd{.fd = socket_.get(), .events = POLLIN, .revents = 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(std::max<std::int64_t>(0, left.count())));
    if (ready == 0)
      return hal::make_error(hal::ErrorCode::kTimeout, "SocketCAN " + config_.interface + ": no frame");
    if (ready < 0 && errno == EINTR) continue;

    canfd_frame raw{};
    iovec buffer{.iov_base = &raw, .iov_len = sizeof raw};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(scm_timestamping)) + CMSG_SPACE(sizeof(std::uint32_t))];
    msghdr message{};
    message.msg_iov = &buffer;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = sizeof control;
    const auto received = ::recvmsg(socket_.get(), &message, MSG_DONTWAIT);
    if (received < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      ++errors_;
      state_ = hal::BusState::kDown;
      return hal::make_error(hal::ErrorCode::kDisconnected,
                             errno_text("SocketCAN " + config_.interface + ": recvmsg"));
    }
    if (received != CAN_MTU && received != CANFD_MTU) {
      ++errors_;
      continue;
    }

    hal::CanFrame frame;
    frame.stamp_source = hal::StampSource::kUserSpace;
    for (cmsghdr* header = CMSG_FIRSTHDR(&message); header != nullptr;
         header = CMSG_NXTHDR(&message, header)) {
      if (header->cmsg_level != SOL_SOCKET) continue;
      if (header->cmsg_type == SO_TIMESTAMPING) {
        scm_timestamping stamps{};
        std::memcpy(&stamps, CMSG_DATA(header), sizeof stamps);
        if (to_ns(stamps.ts[2]) != 0) {
          frame.received.ns = to_ns(stamps.ts[2]);
          frame.stamp_source = hal::StampSource::kHardware;
        } else if (to_ns(stamps.ts[0]) != 0) {
          frame.received.ns = to_ns(stamps.ts[0]);
          frame.stamp_source = hal::StampSource::kKernel;
        }
      } else if (header->cmsg_type == SO_RXQ_OVFL) {
        std::uint32_t dropped = 0;
        std::memcpy(&dropped, CMSG_DATA(header), sizeof dropped);
        drops_ = dropped;
      }
    }
    if (frame.stamp_source == hal::StampSource::kUserSpace) frame.received = host_now();

    if ((raw.can_id & CAN_ERR_FLAG) != 0) {
      apply_error_frame(raw.can_id, raw.data);
      continue;
    }
    frame.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
    frame.remote = (raw.can_id & CAN_RTR_FLAG) != 0;
    frame.id = raw.can_id & (frame.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    frame.fd = received == CANFD_MTU;
    frame.length = std::min<std::uint8_t>(raw.len, frame.fd ? CANFD_MAX_DLEN : CAN_MAX_DLEN);
    std::memcpy(frame.data.data(), raw.data, frame.length);
    if (state_ == hal::BusState::kBusOff) {
      state_ = hal::BusState::kErrorActive;  // traffic again: the controller has left bus-off
      ++recoveries_;
    }
    ++frames_;
    return frame;
  }
}

hal::Status SocketCanBus::send(const hal::CanFrame& frame) {
  const std::uint8_t limit = frame.fd ? CANFD_MAX_DLEN : CAN_MAX_DLEN;
  if (frame.length > limit) {
    return hal::make_error(hal::ErrorCode::kInvalidData, "SocketCAN " + config_.interface + ": frame of " +
                                                             std::to_string(frame.length) + " bytes");
  }
  if (frame.fd && !fd_enabled_) {
    return hal::make_error(hal::ErrorCode::kConfig,
                           "SocketCAN " + config_.interface + ": CAN FD is not enabled");
  }
  canfd_frame raw{};
  raw.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0U) | (frame.remote ? CAN_RTR_FLAG : 0U);
  raw.len = frame.length;
  if (frame.fd) raw.flags = CANFD_FDF;
  std::memcpy(raw.data, frame.data.data(), frame.length);
  const std::size_t size = frame.fd ? CANFD_MTU : CAN_MTU;

  std::scoped_lock lock(send_mutex_);
  if (!socket_.valid())
    return hal::make_error(hal::ErrorCode::kStopped, "SocketCAN " + config_.interface + ": not started");
  if (::send(socket_.get(), &raw, size, 0) != static_cast<ssize_t>(size)) {
    ++errors_;
    return hal::make_error(errno == ENETDOWN ? hal::ErrorCode::kDisconnected : hal::ErrorCode::kIo,
                           errno_text("SocketCAN " + config_.interface + ": send"));
  }
  return {};
}

hal::CanStatistics SocketCanBus::statistics() const {
  return {.frames = frames_.load(), .drops = drops_.load(), .errors = errors_.load()};
}

}  // namespace ravon::drivers::can
