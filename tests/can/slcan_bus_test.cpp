// The SLCAN bus over a pty pair, with this test playing the adapter on the master side.
#include "drivers/can/slcan_bus.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/dsp_protocol.hpp"
#include "drivers/can/file_descriptor.hpp"

using namespace std::chrono_literals;
using ravon::drivers::can::FileDescriptor;
using ravon::drivers::can::SlcanBus;
using ravon::drivers::can::SlcanConfig;

namespace {

// The adapter's side: answers every command with '\r' and records what it was told.
class FakeAdapter {
 public:
  FakeAdapter() : master_(posix_openpt(O_RDWR | O_NOCTTY)) {
    if (!master_.valid() || grantpt(master_.get()) != 0 || unlockpt(master_.get()) != 0) return;
    path_ = ptsname(master_.get());
    // Hold the slave open so the master never sees a hang-up between the bus's open and close.
    slave_ = FileDescriptor(::open(path_.c_str(), O_RDWR | O_NOCTTY));
    termios raw{};
    tcgetattr(slave_.get(), &raw);
    cfmakeraw(&raw);
    tcsetattr(slave_.get(), TCSANOW, &raw);
    thread_ = std::thread([this] { serve(); });
  }
  ~FakeAdapter() {
    stopping_ = true;
    if (thread_.joinable()) thread_.join();
  }

  const std::string& path() const { return path_; }
  void write(const std::string& bytes) {
    std::scoped_lock lock(mutex_);
    if (master_.valid()) {
      ASSERT_EQ(::write(master_.get(), bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    }
  }
  std::vector<std::string> lines() const {
    std::scoped_lock lock(mutex_);
    return lines_;
  }
  // The adapter is unplugged: its side of the line is gone.
  void vanish() {
    stopping_ = true;
    if (thread_.joinable()) thread_.join();
    std::scoped_lock lock(mutex_);
    master_.reset();
    slave_.reset();
  }

 private:
  void serve() {
    std::string partial;
    char bytes[256];
    while (!stopping_) {
      pollfd pfd{.fd = master_.get(), .events = POLLIN, .revents = 0};
      if (::poll(&pfd, 1, 10) <= 0) continue;
      const auto n = ::read(master_.get(), bytes, sizeof bytes);
      if (n <= 0) continue;
      partial.append(bytes, static_cast<std::size_t>(n));
      for (auto end = partial.find('\r'); end != std::string::npos; end = partial.find('\r')) {
        const std::string line = partial.substr(0, end);
        partial.erase(0, end + 1);
        std::scoped_lock lock(mutex_);
        lines_.push_back(line);
        const std::string answer = line.starts_with('t') ? "z\r" : "\r";
        (void)!::write(master_.get(), answer.data(), answer.size());
      }
    }
  }

  mutable std::mutex mutex_;
  FileDescriptor master_;
  FileDescriptor slave_;
  std::string path_;
  std::vector<std::string> lines_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace

class SlcanOverPty : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(adapter_.path().empty()) << "no pty pair on this machine";
    ASSERT_TRUE(bus_.start()) << "start failed";
  }
  FakeAdapter adapter_;
  SlcanBus bus_{
      SlcanConfig{.device = adapter_.path(), .bitrate = 250'000, .timestamps = true, .command_timeout = 1s}};
};

TEST_F(SlcanOverPty, OpensTheChannelWithBitrateAndTimeStamps) {
  const auto lines = adapter_.lines();
  ASSERT_GE(lines.size(), 4U);
  const std::vector<std::string> tail(lines.end() - 3, lines.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"S5", "Z1", "O"}));
  EXPECT_EQ(lines.front(), "C");
  EXPECT_EQ(bus_.state(), ravon::hal::BusState::kErrorActive);
}

TEST_F(SlcanOverPty, ReceivesFramesWithTheAdapterTimeStamps) {
  adapter_.write("t18081122334455667788EA5F\r");  // 59999 ms
  adapter_.write("t1811AA0005\r");                // 5 ms, after the 60 s wrap
  const auto first = bus_.receive(1s);
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_EQ(first->id, 0x180U);
  EXPECT_EQ(first->length, 8);
  EXPECT_EQ(first->data[7], 0x88);
  ASSERT_TRUE(first->adapter_time);
  EXPECT_EQ(first->adapter_time->ticks, 59999U);
  EXPECT_EQ(first->adapter_time->ticks_per_second, 1000U);
  EXPECT_EQ(first->stamp_source, ravon::hal::StampSource::kUserSpace);
  EXPECT_GT(first->received.ns, 0);
  const auto second = bus_.receive(1s);
  ASSERT_TRUE(second) << second.error().message;
  EXPECT_EQ(second->adapter_time->ticks, 60005U);
  EXPECT_GE(second->received, first->received);
  EXPECT_EQ(bus_.statistics().frames, 2U);
}

TEST_F(SlcanOverPty, RejectsAndCountsMalformedLines) {
  adapter_.write("t12\rhello\rt1239\r" + std::string(300, 'x') + "\rt0011FF\r");
  const auto frame = bus_.receive(1s);
  ASSERT_TRUE(frame) << frame.error().message;
  EXPECT_EQ(frame->id, 0x001U);
  EXPECT_EQ(frame->data[0], 0xFF);
  EXPECT_EQ(bus_.malformed_lines(), 4U);
  EXPECT_EQ(bus_.statistics().errors, 4U);
  EXPECT_EQ(bus_.statistics().frames, 1U);
}

TEST_F(SlcanOverPty, SendsFramesAsLines) {
  ravon::hal::CanFrame frame;
  frame.id = 0x123;
  frame.length = 2;
  frame.data[0] = 0xAB;
  frame.data[1] = 0xCD;
  ASSERT_TRUE(bus_.send(frame));
  for (int i = 0; i < 100 && adapter_.lines().back() != "t1232ABCD"; ++i) std::this_thread::sleep_for(5ms);
  EXPECT_EQ(adapter_.lines().back(), "t1232ABCD");
  // The adapter's "z" acknowledgement is consumed, not taken for a frame.
  EXPECT_EQ(bus_.receive(50ms).error().code, ravon::hal::ErrorCode::kTimeout);
}

TEST_F(SlcanOverPty, TimesOutQuietly) {
  const auto nothing = bus_.receive(20ms);
  ASSERT_FALSE(nothing);
  EXPECT_EQ(nothing.error().code, ravon::hal::ErrorCode::kTimeout);
}

TEST_F(SlcanOverPty, ReportsTheAdapterVanishing) {
  adapter_.write("t0010\r");
  ASSERT_TRUE(bus_.receive(1s));
  adapter_.vanish();
  const auto lost = bus_.receive(1s);
  ASSERT_FALSE(lost);
  EXPECT_EQ(lost.error().code, ravon::hal::ErrorCode::kDisconnected);
  EXPECT_EQ(bus_.state(), ravon::hal::BusState::kDown);
  // It stays reported as gone while its tty is missing, without blocking past the timeout.
  const auto still = bus_.receive(10ms);
  ASSERT_FALSE(still);
  EXPECT_EQ(still.error().code, ravon::hal::ErrorCode::kDisconnected);
}

TEST_F(SlcanOverPty, CarriesDspSamplesToTheDecoder) {
  std::string lines;
  for (std::uint32_t i = 0; i < 20; ++i) {
    ravon::hal::WheelSample sample;
    sample.sequence = i;
    sample.ticks = {5 * i, 5 * i, 6 * i, 6 * i};
    sample.stamps.device = {.ticks = 10'000ULL * i + 3, .ticks_per_second = 1'000'000, .counter_bits = 32};
    for (const auto& frame : ravon::drivers::can::dsp::encode_sample(sample)) {
      lines += *ravon::drivers::can::slcan::format_frame(frame);
    }
  }
  adapter_.write(lines);
  ravon::drivers::can::DspDecoder decoder;
  std::vector<ravon::hal::WheelSample> samples;
  while (samples.size() < 20) {
    const auto frame = bus_.receive(1s);
    ASSERT_TRUE(frame) << frame.error().message;
    if (const auto result = decoder.push(*frame); result.sample) samples.push_back(*result.sample);
  }
  EXPECT_EQ(samples.back().ticks[2], 6 * 19);
  EXPECT_EQ(samples.back().stamps.device.ticks, 10'000U * 19 + 3);
  EXPECT_EQ(decoder.statistics().rejected_total(), 0U);
}

TEST(SlcanBus, RefusesABitrateSlcanCannotSet) {
  SlcanBus bus(SlcanConfig{.device = "/dev/null", .bitrate = 83'333});
  const auto started = bus.start();
  ASSERT_FALSE(started);
  EXPECT_EQ(started.error().code, ravon::hal::ErrorCode::kConfig);
}

TEST(SlcanBus, ReportsAMissingDevice) {
  SlcanBus bus(SlcanConfig{.device = "/nonexistent/ttyACM9"});
  const auto started = bus.start();
  ASSERT_FALSE(started);
  EXPECT_NE(started.error().message.find("/nonexistent/ttyACM9"), std::string::npos);
}
