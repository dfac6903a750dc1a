#include "mocks/can/slcan_pty_adapter.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "drivers/can/slcan_protocol.hpp"

namespace ravon::mocks::can {
namespace {

namespace slcan = drivers::can::slcan;

hal::Error os_error(const std::string& what) {
  return {hal::ErrorCode::kIo, what + ": " + std::strerror(errno)};
}

bool is_transmission(std::string_view line) {
  return !line.empty() && std::string_view("tTrRdDbB").find(line[0]) != std::string_view::npos;
}

}  // namespace

hal::Result<std::unique_ptr<SlcanPtyAdapter>> SlcanPtyAdapter::create(
    std::optional<std::filesystem::path> link) {
  std::unique_ptr<SlcanPtyAdapter> adapter(new SlcanPtyAdapter());
  adapter->master_ = drivers::can::FileDescriptor(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!adapter->master_.valid()) return tl::unexpected(os_error("cannot open a pty"));
  if (::grantpt(adapter->master_.get()) != 0 || ::unlockpt(adapter->master_.get()) != 0) {
    return tl::unexpected(os_error("cannot unlock the pty"));
  }
  adapter->slave_path_ = ::ptsname(adapter->master_.get());
  adapter->slave_ =
      drivers::can::FileDescriptor(::open(adapter->slave_path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!adapter->slave_.valid()) return tl::unexpected(os_error("cannot open " + adapter->slave_path_));
  termios raw{};
  ::tcgetattr(adapter->slave_.get(), &raw);
  ::cfmakeraw(&raw);
  ::tcsetattr(adapter->slave_.get(), TCSANOW, &raw);
  if (link) {
    std::error_code ignored;
    if (std::filesystem::is_symlink(*link, ignored)) std::filesystem::remove(*link, ignored);
    std::error_code error;
    std::filesystem::create_symlink(adapter->slave_path_, *link, error);
    if (error) {
      return hal::make_error(hal::ErrorCode::kIo, "cannot link " + link->string() + " to " +
                                                      adapter->slave_path_ + ": " + error.message());
    }
    adapter->link_ = link;
  }
  SlcanPtyAdapter* self = adapter.get();
  adapter->thread_ = std::thread([self] { self->serve(); });
  return adapter;
}

SlcanPtyAdapter::~SlcanPtyAdapter() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
  if (link_) {
    std::error_code ignored;
    std::filesystem::remove(*link_, ignored);
  }
}

void SlcanPtyAdapter::serve() {
  slcan::LineSplitter splitter;
  char bytes[256];
  while (!stopping_) {
    pollfd input{master_.get(), POLLIN, 0};
    if (::poll(&input, 1, 20) <= 0) continue;
    const ssize_t n = ::read(master_.get(), bytes, sizeof bytes);
    if (n <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // no client on the slave right now
      continue;
    }
    splitter.append(std::string_view(bytes, static_cast<std::size_t>(n)));
    while (auto item = splitter.next()) {
      if (item->kind != slcan::LineSplitter::Kind::kLine) continue;
      const std::string_view line = item->line;
      if (line == "O") open_ = true;
      if (line == "C") open_ = false;
      if (line == "Z1") timestamps_ = true;
      if (line == "Z0") timestamps_ = false;
      // Every other command is accepted.
      const char* answer = is_transmission(line) ? transmit(line) : "\r";
      std::scoped_lock lock(write_mutex_);
      (void)!::write(master_.get(), answer, std::strlen(answer));
    }
  }
}

// Acknowledged as adapters do ('z'), or refused (BEL).
const char* SlcanPtyAdapter::transmit(std::string_view line) {
  if (!open_) return "\a";
  auto parsed = slcan::parse_frame(line);
  if (!parsed) return "\a";
  parsed->frame.received = hal::HostTime{std::chrono::duration_cast<std::chrono::nanoseconds>(
                                             std::chrono::system_clock::now().time_since_epoch())
                                             .count()};
  std::scoped_lock lock(transmitted_mutex_);
  if (transmitted_.size() >= kTransmitQueue) return "\a";
  transmitted_.push_back(parsed->frame);
  return "z\r";
}

std::optional<hal::CanFrame> SlcanPtyAdapter::take_transmitted() {
  std::scoped_lock lock(transmitted_mutex_);
  if (transmitted_.empty()) return std::nullopt;
  hal::CanFrame frame = transmitted_.front();
  transmitted_.pop_front();
  return frame;
}

hal::Status SlcanPtyAdapter::send(const hal::CanFrame& frame) {
  auto line = slcan::format_frame(frame);
  if (!line)
    return hal::make_error(hal::ErrorCode::kInvalidData, "SLCAN cannot carry the frame: " + line.error());
  if (timestamps_) {
    const auto now_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                            std::chrono::steady_clock::now().time_since_epoch())
                            .count();
    char stamp[8];
    std::snprintf(stamp, sizeof stamp, "%04X", static_cast<unsigned>(now_ms % slcan::kTimestampModulus));
    line->insert(line->size() - 1, stamp);  // before the '\r'
  }
  std::scoped_lock lock(write_mutex_);
  const char* data = line->data();
  std::size_t left = line->size();
  while (left > 0) {
    const ssize_t written = ::write(master_.get(), data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      return tl::unexpected(os_error("cannot write to the pty " + slave_path_));
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return {};
}

void SlcanPtyAdapter::drain(std::chrono::milliseconds timeout) const {
  // The pty hands written bytes to the slave's queue asynchronously: an empty queue counts only once it
  // has stayed empty for a while.
  using Clock = std::chrono::steady_clock;
  const auto until = Clock::now() + timeout;
  auto empty_since = Clock::now();
  while (Clock::now() < until && Clock::now() - empty_since < std::chrono::milliseconds(200)) {
    int pending = 0;
    if (::ioctl(slave_.get(), FIONREAD, &pending) != 0) return;
    if (pending > 0) empty_since = Clock::now();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace ravon::mocks::can
