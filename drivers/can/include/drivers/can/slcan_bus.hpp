#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

#include "drivers/can/file_descriptor.hpp"
#include "drivers/can/slcan_protocol.hpp"
#include "hal/can_bus.hpp"

namespace ravon::drivers::can {

struct SlcanConfig {
  std::string device;  // the adapter's tty, e.g. /dev/ttyACM0
  std::uint32_t bitrate = 500'000;
  bool timestamps = true;  // ask the adapter for its millisecond stamps (Z1)
  std::chrono::milliseconds command_timeout{500};
};

// A CAN bus behind an SLCAN adapter on a tty: no kernel CAN support needed. receive() and send() may
// run on different threads. An adapter that vanishes is reported (kDisconnected, BusState::kDown)
// and opened again by later receive() calls once its tty is back.
class SlcanBus final : public hal::CanBus {
 public:
  explicit SlcanBus(SlcanConfig config);
  ~SlcanBus() override;
  SlcanBus(const SlcanBus&) = delete;
  SlcanBus& operator=(const SlcanBus&) = delete;

  hal::Status start() override;
  void stop() override;
  hal::Result<hal::CanFrame> receive(std::chrono::milliseconds timeout) override;
  hal::Status send(const hal::CanFrame& frame) override;
  hal::BusState state() const override { return state_.load(); }
  hal::CanStatistics statistics() const override;
  std::uint64_t malformed_lines() const { return malformed_.load(); }

 private:
  hal::Status open_adapter();
  hal::Status command(const std::string& text);
  hal::Status write_all(const std::string& text);
  void close_adapter();
  hal::Result<hal::CanFrame> lost_adapter(const std::string& why);
  // The next frame already buffered, or nothing; counts the other lines it passes.
  std::optional<hal::CanFrame> take_buffered_frame();
  hal::DeviceTime unwrap_stamp(std::uint16_t stamp_ms);

  SlcanConfig config_;
  std::mutex receive_mutex_;
  std::mutex send_mutex_;
  FileDescriptor fd_;  // read under receive_mutex_ or send_mutex_, replaced under both
  std::atomic<bool> running_{false};
  std::atomic<hal::BusState> state_{hal::BusState::kDown};
  slcan::LineSplitter splitter_;
  std::optional<std::uint16_t> last_stamp_ms_;
  std::uint64_t stamp_wraps_ = 0;
  std::atomic<std::uint64_t> frames_{0};
  std::atomic<std::uint64_t> errors_{0};
  std::atomic<std::uint64_t> malformed_{0};
};

}  // namespace ravon::drivers::can
