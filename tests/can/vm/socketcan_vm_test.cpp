// SocketCAN against a real Linux CAN stack: run inside the VM that run-vm-test.sh boots, where the
// init script has made vcan0 (CAN FD, mtu 72) and vcan1 (classic, mtu 16). Not for the host: its
// kernel has no AF_CAN.
#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <thread>

#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/dsp_protocol.hpp"
#include "drivers/can/socketcan_bus.hpp"

using namespace std::chrono_literals;
using ravon::drivers::can::SocketCanBus;
using ravon::drivers::can::SocketCanConfig;
using ravon::hal::BusState;
using ravon::hal::CanFrame;
using ravon::hal::ErrorCode;

namespace {

std::int64_t realtime_ns() {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

CanFrame classic(std::uint32_t id, std::uint8_t length = 8) {
  CanFrame frame;
  frame.id = id;
  frame.length = length;
  for (std::size_t i = 0; i < length; ++i) frame.data[i] = static_cast<std::uint8_t>(id + i);
  return frame;
}

// The DSP's sample `i`: 10 ms apart on its microsecond clock.
ravon::hal::WheelSample dsp_sample(std::uint32_t i, const std::array<std::int64_t, 4>& ticks) {
  ravon::hal::WheelSample sample;
  sample.sequence = i;
  sample.ticks = ticks;
  sample.stamps.device = {.ticks = 10'000ULL * i + 1, .ticks_per_second = 1'000'000, .counter_bits = 32};
  return sample;
}

SocketCanConfig config_for(const char* interface,
                           std::vector<ravon::drivers::can::SocketCanFilter> filters = {}) {
  SocketCanConfig config;
  config.interface = interface;
  config.filters = std::move(filters);
  return config;
}

void run(const std::string& command) {
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

// Sends an error frame as a controller driver would report it, through a raw socket of our own.
void inject_error_frame(const char* interface, canid_t error_class, std::uint8_t controller_detail = 0) {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  ASSERT_GE(fd, 0);
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(if_nametoindex(interface));
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  can_frame frame{};
  frame.can_id = CAN_ERR_FLAG | error_class;
  frame.len = CAN_ERR_DLC;
  frame.data[1] = controller_detail;
  EXPECT_EQ(::write(fd, &frame, sizeof frame), static_cast<ssize_t>(sizeof frame)) << std::strerror(errno);
  ::close(fd);
}

}  // namespace

TEST(SocketCanVm, SendsAndReceivesWithKernelStamps) {
  SocketCanBus sender(config_for("vcan0"));
  SocketCanBus receiver(config_for("vcan0"));
  ASSERT_TRUE(sender.start());
  ASSERT_TRUE(receiver.start());
  EXPECT_EQ(receiver.state(), BusState::kErrorActive);
  const auto before = realtime_ns();
  ASSERT_TRUE(sender.send(classic(0x180)));
  const auto frame = receiver.receive(1s);
  const auto after = realtime_ns();
  ASSERT_TRUE(frame) << frame.error().message;
  EXPECT_EQ(frame->id, 0x180U);
  EXPECT_EQ(frame->length, 8);
  EXPECT_EQ(frame->data[7], 0x180 + 7 - 256);
  EXPECT_EQ(frame->stamp_source, ravon::hal::StampSource::kKernel);
  EXPECT_GE(frame->received.ns, before);
  EXPECT_LE(frame->received.ns, after);
}

TEST(SocketCanVm, FiltersById) {
  SocketCanBus sender(config_for("vcan0"));
  SocketCanBus receiver(config_for("vcan0", {{.id = 0x180, .mask = 0x7FC, .extended = false}}));
  ASSERT_TRUE(sender.start() && receiver.start());
  for (const std::uint32_t id : {0x100U, 0x180U, 0x181U, 0x184U, 0x182U, 0x280U})
    ASSERT_TRUE(sender.send(classic(id)));
  for (const std::uint32_t id : {0x180U, 0x181U, 0x182U}) {
    const auto frame = receiver.receive(1s);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_EQ(frame->id, id);
  }
  EXPECT_EQ(receiver.receive(50ms).error().code, ErrorCode::kTimeout);
}

TEST(SocketCanVm, CountsDropsUnderAFlood) {
  SocketCanBus sender(config_for("vcan0"));
  auto small_buffer = config_for("vcan0");
  small_buffer.receive_buffer_bytes = 4096;
  SocketCanBus receiver(small_buffer);
  ASSERT_TRUE(sender.start() && receiver.start());
  constexpr int kFlood = 5000;
  int sent = 0;
  for (int i = 0; i < kFlood; ++i) {
    if (sender.send(classic(0x300, 8))) {
      ++sent;
    } else {
      std::this_thread::sleep_for(1ms);  // our own send buffer is full: let the queue move on
    }
  }
  std::uint64_t received = 0;
  while (receiver.receive(100ms)) ++received;
  // The kernel stamps a frame with the socket's drop count when it queues it: the frames queued
  // before the overflow say 0, so one more frame after the flood carries the total.
  ASSERT_TRUE(sender.send(classic(0x301)));
  const auto marker = receiver.receive(1s);
  ASSERT_TRUE(marker) << marker.error().message;
  ++received;
  const auto statistics = receiver.statistics();
  EXPECT_EQ(statistics.frames, received);
  EXPECT_GT(statistics.drops, 0U) << "sent " << sent << ", received " << received;
  EXPECT_LE(statistics.frames + statistics.drops, static_cast<std::uint64_t>(sent) + 1);
  std::printf("flood: sent %d, received %llu, dropped (SO_RXQ_OVFL) %llu\n", sent + 1,
              static_cast<unsigned long long>(received), static_cast<unsigned long long>(statistics.drops));
}

TEST(SocketCanVm, InterfaceDownIsReportedAndRecoveredWithoutARestart) {
  SocketCanBus sender(config_for("vcan0"));
  SocketCanBus receiver(config_for("vcan0"));
  ASSERT_TRUE(sender.start() && receiver.start());
  run("ip link set vcan0 down");
  const auto down = receiver.receive(500ms);
  ASSERT_FALSE(down);
  EXPECT_EQ(down.error().code, ErrorCode::kDisconnected) << down.error().message;
  EXPECT_EQ(receiver.state(), BusState::kDown);
  EXPECT_FALSE(sender.send(classic(0x111)));
  EXPECT_EQ(receiver.receive(20ms).error().code, ErrorCode::kDisconnected);  // still down

  run("ip link set vcan0 up");
  ASSERT_TRUE(sender.send(classic(0x222)));
  auto frame = receiver.receive(1s);
  ASSERT_TRUE(frame) << frame.error().message;
  EXPECT_EQ(frame->id, 0x222U);
  EXPECT_EQ(receiver.state(), BusState::kErrorActive);
  EXPECT_EQ(receiver.recoveries(), 1U);
}

TEST(SocketCanVm, ErrorFramesDriveTheBusState) {
  SocketCanBus sender(config_for("vcan0"));
  SocketCanBus receiver(config_for("vcan0"));
  ASSERT_TRUE(sender.start() && receiver.start());

  inject_error_frame("vcan0", CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE);
  EXPECT_EQ(receiver.receive(100ms).error().code, ErrorCode::kTimeout);  // error frames are not data
  EXPECT_EQ(receiver.state(), BusState::kErrorPassive);

  inject_error_frame("vcan0", CAN_ERR_BUSOFF);
  EXPECT_FALSE(receiver.receive(100ms));
  EXPECT_EQ(receiver.state(), BusState::kBusOff);

  inject_error_frame("vcan0", CAN_ERR_RESTARTED);
  EXPECT_FALSE(receiver.receive(100ms));
  EXPECT_EQ(receiver.state(), BusState::kErrorActive);
  EXPECT_EQ(receiver.statistics().errors, 3U);

  inject_error_frame("vcan0", CAN_ERR_BUSOFF);
  ASSERT_TRUE(sender.send(classic(0x333)));  // traffic again: the controller is back
  const auto frame = receiver.receive(1s);
  ASSERT_TRUE(frame) << frame.error().message;
  EXPECT_EQ(receiver.state(), BusState::kErrorActive);
}

TEST(SocketCanVm, CanFdWhereTheInterfaceSupportsIt) {
  SocketCanBus sender(config_for("vcan0"));
  SocketCanBus receiver(config_for("vcan0"));
  ASSERT_TRUE(sender.start() && receiver.start());
  EXPECT_TRUE(receiver.fd_enabled());
  CanFrame fd = classic(0x123, 0);
  fd.fd = true;
  fd.length = 64;
  for (std::size_t i = 0; i < 64; ++i) fd.data[i] = static_cast<std::uint8_t>(255 - i);
  ASSERT_TRUE(sender.send(fd));
  ASSERT_TRUE(sender.send(classic(0x124)));
  const auto got_fd = receiver.receive(1s);
  ASSERT_TRUE(got_fd) << got_fd.error().message;
  EXPECT_TRUE(got_fd->fd);
  EXPECT_EQ(got_fd->length, 64);
  EXPECT_EQ(got_fd->data, fd.data);
  const auto got_classic = receiver.receive(1s);
  ASSERT_TRUE(got_classic);
  EXPECT_FALSE(got_classic->fd);

  SocketCanBus classic_only(config_for("vcan1"));
  ASSERT_TRUE(classic_only.start());
  EXPECT_FALSE(classic_only.fd_enabled());
  const auto refused = classic_only.send(fd);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, ErrorCode::kConfig);
}

TEST(SocketCanVm, DspSamplesSurviveTheRealStack) {
  SocketCanBus dsp_side(config_for("vcan0"));
  SocketCanBus host_side(config_for(
      "vcan0", {{.id = ravon::drivers::can::dsp::kWheelTicksId, .mask = 0x7FC, .extended = false}}));
  ASSERT_TRUE(dsp_side.start() && host_side.start());
  for (std::uint32_t i = 0; i < 50; ++i) {
    for (const auto& frame :
         ravon::drivers::can::dsp::encode_sample(dsp_sample(i, {100 * i, 100 * i, 99 * i, 101 * i})))
      ASSERT_TRUE(dsp_side.send(frame));
  }
  ravon::drivers::can::DspDecoder decoder;
  std::uint64_t samples = 0;
  while (auto frame = host_side.receive(100ms)) {
    if (const auto result = decoder.push(*frame); result.sample) {
      ++samples;
      EXPECT_EQ(result.sample->ticks[3], 101 * static_cast<std::int64_t>(result.sample->sequence));
    }
  }
  EXPECT_EQ(samples, 50U);
  EXPECT_EQ(decoder.statistics().rejected_total(), 0U);
}

// Issue 24's flood on the real stack: 8000 foreign frames a second beside the DSP's 100 samples a second,
// read without a kernel filter, so that the decoder sees and counts every foreign frame. A receive buffer
// of 1 MiB (SocketCanConfig::receive_buffer_bytes) rides out the scheduling stalls of the emulated VM.
TEST(SocketCanVm, AFloodOfForeignFramesLosesNoDspSampleAndIsCounted) {
  SocketCanBus dsp_side(config_for("vcan0"));
  SocketCanBus flood_side(config_for("vcan0"));
  auto receiving = config_for("vcan0");
  receiving.receive_buffer_bytes = 1 << 20;
  SocketCanBus host_side(receiving);
  ASSERT_TRUE(dsp_side.start() && flood_side.start() && host_side.start());
  constexpr std::uint32_t kSamples = 200;  // 2 s
  constexpr int kForeignPerSample = 80;
  int foreign_sent = 0;
  std::atomic<bool> done{false};
  ravon::drivers::can::DspDecoder decoder;
  double cpu_s = 0;
  std::thread reader([&] {
    timespec start{}, end{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &start);
    for (;;) {
      auto frame = host_side.receive(200ms);
      if (frame) {
        decoder.push(*frame);
      } else if (done) {
        break;
      }
    }
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &end);
    cpu_s = static_cast<double>(end.tv_sec - start.tv_sec) +
            static_cast<double>(end.tv_nsec - start.tv_nsec) * 1e-9;
  });
  const auto begin = std::chrono::steady_clock::now();
  auto next = begin;
  for (std::uint32_t i = 0; i < kSamples; ++i) {
    for (const auto& frame :
         ravon::drivers::can::dsp::encode_sample(dsp_sample(i, {50 * i, 50 * i, 50 * i, 50 * i})))
      EXPECT_TRUE(dsp_side.send(frame));
    for (int k = 0; k < kForeignPerSample; ++k) {
      while (!flood_side.send(classic(0x300 + static_cast<std::uint32_t>(k % 16))))
        std::this_thread::sleep_for(100us);
      ++foreign_sent;
    }
    next += 10ms;
    std::this_thread::sleep_until(next);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  done = true;
  reader.join();
  const auto& statistics = decoder.statistics();
  std::printf(
      "vcan flood: %u DSP samples and %d foreign frames in %.1f s; decoded %llu samples, counted %llu "
      "foreign frames, %llu dropped by the socket; the reading thread used %.1f %% of a (virtual) core\n",
      kSamples, foreign_sent, wall_s, static_cast<unsigned long long>(statistics.samples),
      static_cast<unsigned long long>(statistics.foreign_frames),
      static_cast<unsigned long long>(host_side.statistics().drops), 100.0 * cpu_s / wall_s);
  EXPECT_EQ(statistics.samples, kSamples);
  EXPECT_EQ(statistics.missed_samples, 0U);
  EXPECT_EQ(statistics.rejected_total(), 0U);
  EXPECT_EQ(statistics.foreign_frames, static_cast<std::uint64_t>(foreign_sent));
  EXPECT_EQ(host_side.statistics().drops, 0U);
}
