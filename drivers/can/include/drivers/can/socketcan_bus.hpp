#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "drivers/can/file_descriptor.hpp"
#include "hal/can_bus.hpp"

namespace ravon::drivers::can {

struct SocketCanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;  // bits that must match; 0 lets everything through
  bool extended = false;
};

struct SocketCanConfig {
  std::string interface = "can0";
  std::vector<SocketCanFilter> filters;  // empty: every frame
  bool fd = true;                        // receive and send CAN FD where the interface's MTU allows it
  bool error_frames = true;              // map the controller's error frames to the bus state
  int receive_buffer_bytes = 0;          // SO_RCVBUF; 0 keeps the kernel's default
};

// A Linux SocketCAN raw socket. Frames carry the hardware receive stamp where the interface gives
// one, the kernel's software stamp otherwise (SO_TIMESTAMPING); drops are the socket's overflow
// counter (SO_RXQ_OVFL). An interface that goes down, or a controller in bus-off, is reported through
// state() and kDisconnected errors, and picked up again once it is back, with no restart.
// One thread may receive while others send.
class SocketCanBus final : public hal::CanBus {
 public:
  explicit SocketCanBus(SocketCanConfig config);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  hal::Status start() override;
  void stop() override;
  hal::Result<hal::CanFrame> receive(std::chrono::milliseconds timeout) override;
  hal::Status send(const hal::CanFrame& frame) override;
  hal::BusState state() const override { return state_.load(); }
  hal::CanStatistics statistics() const override;

  bool fd_enabled() const { return fd_enabled_.load(); }
  std::uint64_t recoveries() const { return recoveries_.load(); }

 private:
  hal::Status open_socket();
  void apply_error_frame(std::uint32_t can_id, const std::uint8_t* data);
  bool interface_up() const;
  // While down: whether the interface is back (same index) or came back as a new one (reopened).
  hal::Status wait_for_interface(std::chrono::milliseconds timeout);

  SocketCanConfig config_;
  std::mutex receive_mutex_;
  std::mutex send_mutex_;
  FileDescriptor socket_;  // read under either mutex, replaced under both
  unsigned interface_index_ = 0;
  std::atomic<bool> running_{false};
  std::atomic<bool> fd_enabled_{false};
  std::atomic<hal::BusState> state_{hal::BusState::kDown};
  std::atomic<std::uint64_t> frames_{0};
  std::atomic<std::uint64_t> drops_{0};
  std::atomic<std::uint64_t> errors_{0};
  std::atomic<std::uint64_t> recoveries_{0};
};

}  // namespace ravon::drivers::can
