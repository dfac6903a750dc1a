#pragma once
// An SLCAN adapter emulated on a pty, for the bench without kernel CAN: a program that opens the pty's
// slave side (drivers::can::SlcanBus, e.g. the rig's can.device) sees an adapter that accepts its
// commands and receives the frames given to send(), with millisecond stamps once it asked for them (Z1).
// The frames it transmits while the channel is open wait for take_transmitted(), as they would go onto a
// bus; a transmission while the channel is closed, or beyond kTransmitQueue waiting, is refused (BEL).
// The slave's path may be linked at a fixed name (the bench rig's /tmp/ravon-bench-slcan).
#include <atomic>
#include <chrono>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "drivers/can/file_descriptor.hpp"
#include "hal/can.hpp"
#include "hal/result.hpp"

namespace ravon::mocks::can {

class SlcanPtyAdapter {
 public:
  static constexpr std::size_t kTransmitQueue = 64;

  // `link`: a symbolic link to the slave created (replacing an earlier link) and removed again at the end.
  static hal::Result<std::unique_ptr<SlcanPtyAdapter>> create(std::optional<std::filesystem::path> link);
  ~SlcanPtyAdapter();
  SlcanPtyAdapter(const SlcanPtyAdapter&) = delete;
  SlcanPtyAdapter& operator=(const SlcanPtyAdapter&) = delete;

  const std::string& slave_path() const { return slave_path_; }
  bool channel_open() const { return open_; }  // the host sent 'O' and no 'C' since
  // Writes the frame as a received-frame line; kInvalidData when SLCAN cannot carry it.
  hal::Status send(const hal::CanFrame& frame);
  // The oldest frame the host transmitted that is still waiting, if any.
  std::optional<hal::CanFrame> take_transmitted();
  // Waits until the client has read every line sent (or `timeout` passed), so that ending the adapter
  // loses none of them.
  void drain(std::chrono::milliseconds timeout) const;

 private:
  SlcanPtyAdapter() = default;
  void serve();
  // The answer to a line that transmits a frame.
  const char* transmit(std::string_view line);

  drivers::can::FileDescriptor master_;
  drivers::can::FileDescriptor slave_;  // held open so the master never sees a hang-up between clients
  std::string slave_path_;
  std::optional<std::filesystem::path> link_;
  std::mutex write_mutex_;
  std::mutex transmitted_mutex_;
  std::deque<hal::CanFrame> transmitted_;
  std::atomic<bool> open_{false};
  std::atomic<bool> timestamps_{false};
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace ravon::mocks::can
