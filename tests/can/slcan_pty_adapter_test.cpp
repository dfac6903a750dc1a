// The SLCAN adapter emulated on a pty: the frames its host transmits wait for take_transmitted(), as they
// would go onto the bus; a transmission before the host opened the channel is refused.
#include "mocks/can/slcan_pty_adapter.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "drivers/can/slcan_bus.hpp"

namespace ravon::mocks::can {
namespace {

using namespace std::chrono_literals;

std::optional<hal::CanFrame> transmitted_within(SlcanPtyAdapter& adapter, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (auto frame = adapter.take_transmitted()) return frame;
    std::this_thread::sleep_for(5ms);
  }
  return std::nullopt;
}

TEST(SlcanPtyAdapter, TheHostsTransmissionsWaitInOrder) {
  auto adapter = SlcanPtyAdapter::create(std::nullopt);
  ASSERT_TRUE(adapter) << adapter.error().message;
  drivers::can::SlcanBus host(drivers::can::SlcanConfig{(*adapter)->slave_path()});
  ASSERT_TRUE(host.start());
  for (std::uint8_t i = 0; i < 3; ++i) {
    hal::CanFrame frame;
    frame.id = 0x198;
    frame.length = 2;
    frame.data[0] = i;
    frame.data[1] = 0xA5;
    ASSERT_TRUE(host.send(frame));
  }
  for (std::uint8_t i = 0; i < 3; ++i) {
    const auto frame = transmitted_within(**adapter, 2s);
    ASSERT_TRUE(frame) << "frame " << int{i};
    EXPECT_EQ(frame->id, 0x198U);
    EXPECT_EQ(frame->length, 2);
    EXPECT_EQ(frame->data[0], i);
    EXPECT_EQ(frame->data[1], 0xA5);
  }
  EXPECT_FALSE((*adapter)->take_transmitted());
  host.stop();
}

TEST(SlcanPtyAdapter, RefusesATransmissionWhileTheChannelIsClosed) {
  auto adapter = SlcanPtyAdapter::create(std::nullopt);
  ASSERT_TRUE(adapter) << adapter.error().message;
  const int fd = ::open((*adapter)->slave_path().c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0);
  const std::string line = "t1981AA\r";
  ASSERT_EQ(::write(fd, line.data(), line.size()), static_cast<ssize_t>(line.size()));
  pollfd answer{fd, POLLIN, 0};
  ASSERT_EQ(::poll(&answer, 1, 2000), 1);
  char reply = 0;
  ASSERT_EQ(::read(fd, &reply, 1), 1);
  EXPECT_EQ(reply, '\a');
  EXPECT_FALSE((*adapter)->take_transmitted());
  ::close(fd);
}

}  // namespace
}  // namespace ravon::mocks::can
