#include "drivers/can/slcan_bus.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "errno_text.hpp"
#include "host_clock.hpp"

namespace ravon::drivers::can {
namespace {

int remaining_ms(std::chrono::steady_clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  return static_cast<int>(std::max<std::int64_t>(0, left.count()));
}

}  // namespace

SlcanBus::SlcanBus(SlcanConfig config) : config_(std::move(config)) {}

SlcanBus::~SlcanBus() {
  stop();
}

hal::Status SlcanBus::start() {
  if (!slcan::bitrate_command(config_.bitrate)) {
    return hal::make_error(hal::ErrorCode::kConfig, "SLCAN " + config_.device + ": no SLCAN bit rate " +
                                                        std::to_string(config_.bitrate));
  }
  std::scoped_lock lock(receive_mutex_, send_mutex_);
  running_ = true;
  return open_adapter();
}

void SlcanBus::stop() {
  running_ = false;
  std::scoped_lock lock(receive_mutex_, send_mutex_);
  if (fd_.valid()) {
    (void)write_all("C\r");
    close_adapter();
  }
}

// Called with both mutexes held.
hal::Status SlcanBus::open_adapter() {
  FileDescriptor fd(::open(config_.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!fd.valid())
    return hal::make_error(hal::ErrorCode::kDisconnected, errno_text("SLCAN: open " + config_.device));
  termios attributes{};
  if (tcgetattr(fd.get(), &attributes) == 0) {
    cfmakeraw(&attributes);
    cfsetspeed(&attributes, B115200);  // USB adapters ignore it; a real UART adapter needs it
    tcsetattr(fd.get(), TCSANOW, &attributes);
  }
  fd_ = std::move(fd);
  splitter_ = {};
  last_stamp_ms_.reset();
  stamp_wraps_ = 0;

  (void)write_all("C\r");  // the channel may still be open from before; its answer does not matter
  (void)command("");       // swallow that answer, if any
  auto status = command(*slcan::bitrate_command(config_.bitrate))
                    .and_then([this] { return command(config_.timestamps ? "Z1" : "Z0"); })
                    .and_then([this] { return command("O"); });
  if (!status) {
    close_adapter();
    return status;
  }
  state_ = hal::BusState::kErrorActive;
  return {};
}

void SlcanBus::close_adapter() {
  fd_.reset();
  state_ = hal::BusState::kDown;
}

hal::Status SlcanBus::write_all(const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const auto n = ::write(fd_.get(), text.data() + written, text.size() - written);
    if (n < 0 && errno == EAGAIN) {
      pollfd pfd{.fd = fd_.get(), .events = POLLOUT, .revents = 0};
      if (::poll(&pfd, 1, static_cast<int>(config_.command_timeout.count())) == 0) {
        return hal::make_error(hal::ErrorCode::kTimeout,
                               "SLCAN " + config_.device + ": the adapter takes no more bytes");
      }
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      return hal::make_error(hal::ErrorCode::kIo, errno_text("SLCAN " + config_.device + ": write"));
    written += static_cast<std::size_t>(n);
  }
  return {};
}

// Sends a command (empty: only waits) and waits for its '\r' or BEL.
hal::Status SlcanBus::command(const std::string& text) {
  if (!text.empty()) {
    if (auto written = write_all(text + "\r"); !written) return written;
  }
  const auto deadline = std::chrono::steady_clock::now() + config_.command_timeout;
  char bytes[256];
  for (;;) {
    while (const auto item = splitter_.next()) {
      if (item->kind == slcan::LineSplitter::Kind::kRefusal) {
        return hal::make_error(hal::ErrorCode::kConfig,
                               "SLCAN " + config_.device + ": adapter refused \"" + text + "\"");
      }
      if (item->kind == slcan::LineSplitter::Kind::kLine && item->line.empty()) return {};
    }
    pollfd pfd{.fd = fd_.get(), .events = POLLIN, .revents = 0};
    if (::poll(&pfd, 1, remaining_ms(deadline)) <= 0) {
      return hal::make_error(hal::ErrorCode::kTimeout,
                             "SLCAN " + config_.device + ": no answer to \"" + text + "\"");
    }
    const auto n = ::read(fd_.get(), bytes, sizeof bytes);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
      return hal::make_error(hal::ErrorCode::kDisconnected, errno_text("SLCAN " + config_.device + ": read"));
    }
    if (n > 0) splitter_.append({bytes, static_cast<std::size_t>(n)});
  }
}

hal::DeviceTime SlcanBus::unwrap_stamp(std::uint16_t stamp_ms) {
  if (last_stamp_ms_ && stamp_ms < *last_stamp_ms_) ++stamp_wraps_;
  last_stamp_ms_ = stamp_ms;
  return {.ticks = stamp_wraps_ * slcan::kTimestampModulus + stamp_ms,
          .ticks_per_second = 1000,
          .counter_bits = 64};
}

std::optional<hal::CanFrame> SlcanBus::take_buffered_frame() {
  while (const auto item = splitter_.next()) {
    switch (item->kind) {
      case slcan::LineSplitter::Kind::kRefusal:
        ++errors_;
        continue;  // a send the adapter refused
      case slcan::LineSplitter::Kind::kOverlong:
        ++malformed_;
        continue;
      case slcan::LineSplitter::Kind::kLine:
        break;
    }
    const auto line = item->line;
    if (line.empty() || line == "z" || line == "Z") continue;  // acknowledgements of our sends
    auto parsed = slcan::parse_frame(line);
    if (!parsed) {
      ++malformed_;
      continue;
    }
    parsed->frame.received = host_now();
    parsed->frame.stamp_source = hal::StampSource::kUserSpace;
    if (parsed->timestamp_ms) parsed->frame.adapter_time = unwrap_stamp(*parsed->timestamp_ms);
    ++frames_;
    return parsed->frame;
  }
  return std::nullopt;
}

hal::Result<hal::CanFrame> SlcanBus::lost_adapter(const std::string& why) {
  {
    std::scoped_lock lock(send_mutex_);
    close_adapter();
  }
  ++errors_;
  return hal::make_error(hal::ErrorCode::kDisconnected,
                         "SLCAN " + config_.device + ": adapter gone (" + why + ")");
}

hal::Result<hal::CanFrame> SlcanBus::receive(std::chrono::milliseconds timeout) {
  std::scoped_lock lock(receive_mutex_);
  if (!running_)
    return hal::make_error(hal::ErrorCode::kStopped, "SLCAN " + config_.device + ": not started");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  if (!fd_.valid()) {
    std::scoped_lock send_lock(send_mutex_);
    if (auto reopened = open_adapter(); !reopened) {
      std::this_thread::sleep_for(timeout);
      return tl::unexpected(reopened.error());
    }
  }
  char bytes[512];
  for (;;) {
    if (auto frame = take_buffered_frame()) return *frame;
    pollfd pfd{.fd = fd_.get(), .events = POLLIN, .revents = 0};
    const int ready = ::poll(&pfd, 1, remaining_ms(deadline));
    if (ready == 0)
      return hal::make_error(hal::ErrorCode::kTimeout, "SLCAN " + config_.device + ": no frame");
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return lost_adapter(errno_text("poll"));
    const auto n = ::read(fd_.get(), bytes, sizeof bytes);
    if (n > 0) {
      splitter_.append({bytes, static_cast<std::size_t>(n)});
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    return lost_adapter(n == 0 ? std::string("end of file") : errno_text("read"));
  }
}

hal::Status SlcanBus::send(const hal::CanFrame& frame) {
  auto line = slcan::format_frame(frame);
  if (!line)
    return hal::make_error(hal::ErrorCode::kInvalidData, "SLCAN " + config_.device + ": " + line.error());
  std::scoped_lock lock(send_mutex_);
  if (!fd_.valid())
    return hal::make_error(hal::ErrorCode::kDisconnected, "SLCAN " + config_.device + ": not open");
  return write_all(*line);
}

hal::CanStatistics SlcanBus::statistics() const {
  return {.frames = frames_.load(), .drops = 0, .errors = errors_.load() + malformed_.load()};
}

}  // namespace ravon::drivers::can
