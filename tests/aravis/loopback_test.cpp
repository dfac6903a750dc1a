// The driver against ravon-fake-stereo over the real GigE Vision protocol on loopback.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <thread>

#include "drivers/aravis/stereo_camera.hpp"
#include "fake_rig.hpp"

namespace ravon::aravis::testing {
namespace {

using namespace std::chrono_literals;

class Loopback : public ::testing::Test {
 protected:
  void SetUp() override {
    if (auto why = loopback_unavailable(addresses()))
      GTEST_SKIP() << "no loopback addresses for fake cameras: " << *why;
    source_ = source();
    auto library = fake_stereo::load_library(source_);
    ASSERT_TRUE(library) << library.error().message;
    library_ = std::move(*library);
  }

  virtual FakeRigAddresses addresses() const = 0;
  virtual fake_stereo::SourceOptions source() const { return test_source(); }

  // The source frame a received image carries, checked byte for byte against the source within `roi`.
  ::testing::AssertionResult identical_to_source(const hal::CameraFrame& frame, bool right,
                                                 const Roi& roi) const {
    const auto index = library_->frame_for_stamp(frame.stamps.device.ticks);
    if (!index)
      return ::testing::AssertionFailure() << "stamp " << frame.stamps.device.ticks << " is no source frame";
    const hal::Image& image = frame.image;
    if (image.width() != roi.width || image.height() != roi.height) {
      return ::testing::AssertionFailure() << "image is " << image.width() << "x" << image.height();
    }
    const fake_stereo::LibraryFrame& source = library_->frames()[*index];
    const std::vector<std::uint8_t>& pixels = right ? source.right : source.left;
    for (int y = 0; y < roi.height; ++y) {
      const std::uint8_t* expected =
          pixels.data() + static_cast<std::size_t>(y + roi.y) * static_cast<std::size_t>(library_->width()) +
          static_cast<std::size_t>(roi.x);
      if (std::memcmp(image.row(y), expected, static_cast<std::size_t>(roi.width)) != 0) {
        return ::testing::AssertionFailure() << "row " << y << " of source frame " << *index << " differs";
      }
    }
    return ::testing::AssertionSuccess();
  }

  Roi full_frame() const { return Roi{0, 0, library_->width(), library_->height()}; }

  fake_stereo::SourceOptions source_;
  std::optional<fake_stereo::FrameLibrary> library_;
};

class ByteIdentical : public Loopback {
 protected:
  FakeRigAddresses addresses() const override { return {"127.0.3.1", "127.0.3.2", "BYTES-L", "BYTES-R"}; }
};

TEST_F(ByteIdentical, DeliversPairsIdenticalToTheSourceWithMonotonicPairedStamps) {
  ChildProcess server = serve(addresses(), source_, "both");
  ASSERT_TRUE(server.running()) << server.output();
  StereoRigConfig config = loopback_config(addresses());
  auto camera = AravisStereoCamera::open(config);
  ASSERT_TRUE(camera) << camera.error().message;
  ASSERT_TRUE((*camera)->start());
  constexpr int kPairs = 20;
  std::uint64_t last_stamp = 0;
  std::uint64_t last_sequence = 0;
  for (int i = 0; i < kPairs; ++i) {
    auto pair = (*camera)->receive(5s);
    ASSERT_TRUE(pair) << "pair " << i << ": " << pair.error().message;
    const std::uint64_t left = pair->left.stamps.device.ticks;
    const std::uint64_t right = pair->right.stamps.device.ticks;
    EXPECT_LE(std::max(left, right) - std::min(left, right),
              static_cast<std::uint64_t>(config.pairing.tolerance.count()));
    if (i > 0) {
      EXPECT_GT(left, last_stamp) << "pair " << i;
      EXPECT_GT(pair->sequence, last_sequence);
    }
    EXPECT_GT(pair->left.stamps.host_arrival.ns, 0);
    EXPECT_TRUE(identical_to_source(pair->left, false, full_frame())) << "pair " << i << " left";
    EXPECT_TRUE(identical_to_source(pair->right, true, full_frame())) << "pair " << i << " right";
    last_stamp = left;
    last_sequence = pair->sequence;
  }
  // Aravis's own buffer counts are read after each buffer is handed on, and once more at stop: before
  // stop() the last delivered buffer may not be counted yet.
  (*camera)->stop();
  const RigStatistics statistics = (*camera)->rig_statistics();
  EXPECT_GE(statistics.pairing.pairs, static_cast<std::uint64_t>(kPairs));
  EXPECT_GE(statistics.left.frames, static_cast<std::uint64_t>(kPairs));
  EXPECT_GE(statistics.left.completed, static_cast<std::uint64_t>(kPairs));
}

class SimulatedWorld : public Loopback {
 protected:
  FakeRigAddresses addresses() const override { return {"127.0.8.1", "127.0.8.2", "SIM-L", "SIM-R"}; }
  fake_stereo::SourceOptions source() const override {
    fake_stereo::SourceOptions sim;
    sim.kind = "sim";
    sim.max_frames = 6;
    return sim;
  }
};

TEST_F(SimulatedWorld, ServesTheRenderedPairsByteIdentical) {
  // Rendering takes a while in a sanitizer build: the server may take long to be ready.
  ChildProcess server = serve(addresses(), source_, "both", {"--sim-scenario", source_.sim_scenario}, 180s);
  ASSERT_TRUE(server.running()) << server.output();
  auto camera = AravisStereoCamera::open(loopback_config(addresses()));
  ASSERT_TRUE(camera) << camera.error().message;
  ASSERT_TRUE((*camera)->start());
  for (int i = 0; i < 6; ++i) {
    auto pair = (*camera)->receive(5s);
    ASSERT_TRUE(pair) << "pair " << i << ": " << pair.error().message;
    EXPECT_TRUE(identical_to_source(pair->left, false, full_frame())) << "pair " << i << " left";
    EXPECT_TRUE(identical_to_source(pair->right, true, full_frame())) << "pair " << i << " right";
  }
  (*camera)->stop();
}

class PacketLoss : public Loopback, public ::testing::WithParamInterface<int> {
 protected:
  FakeRigAddresses addresses() const override {
    const std::string net = "127.0." + std::to_string(10 + GetParam() % 200) + ".";
    // Serials of its own too: a driver that found another test's camera would take control of it.
    const std::string serial = "LOSS" + std::to_string(GetParam());
    return {net + "1", net + "2", serial + "-L", serial + "-R"};
  }
};

TEST_P(PacketLoss, NeverDeliversACorruptedImageAndCountsTheLosses) {
  ChildProcess server = serve(addresses(), source_, "both", {"--loss", std::to_string(GetParam())});
  ASSERT_TRUE(server.running()) << server.output();
  StereoRigConfig config = loopback_config(addresses());
  // A small region, so that whole pairs still get through: in 24 small packets at 1 % (so that some 700
  // packets sent make a loss all but certain), in 6 large ones at 5 %, and at 20 % in a quarter of that
  // region, one large packet between leader and trailer (a pair then gets through about one time in four).
  const Roi roi = GetParam() >= 200 ? Roi{64, 32, 128, 64} : Roi{64, 32, 256, 128};
  for (CameraConfig* camera : {&config.left, &config.right}) {
    camera->roi = roi;
    camera->packet_size = GetParam() >= 50 ? 9000 : 1500;
  }
  // The automatic socket buffer is sized to the payload: for 8 KiB it holds about one jumbo packet, and the
  // receiver would drop packets of its own on a loaded machine. The system's default buffer holds frames.
  config.transport.socket_buffer_auto = GetParam() < 200;
  config.transport.frame_timeout = 3s;
  auto camera = AravisStereoCamera::open(config);
  ASSERT_TRUE(camera) << camera.error().message;
  ASSERT_TRUE((*camera)->start());
  constexpr int kPairs = 15;
  for (int received = 0; received < kPairs;) {
    auto pair = (*camera)->receive(10s);
    ASSERT_TRUE(pair) << "after " << received << " pairs: " << pair.error().message;
    ASSERT_TRUE(identical_to_source(pair->left, false, roi)) << "pair " << received << " left";
    ASSERT_TRUE(identical_to_source(pair->right, true, roi)) << "pair " << received << " right";
    ++received;
  }
  const RigStatistics statistics = (*camera)->rig_statistics();
  (*camera)->stop();
  const std::uint64_t missing = statistics.left.missing_packets + statistics.right.missing_packets;
  const std::uint64_t dropped = statistics.left.incomplete + statistics.left.timed_out +
                                statistics.right.incomplete + statistics.right.timed_out +
                                statistics.left.failed + statistics.right.failed;
  EXPECT_GT(missing, 0u) << "lost packets must show in the statistics";
  EXPECT_GT(dropped, 0u) << "frames with lost packets must be counted as dropped";
}

INSTANTIATE_TEST_SUITE_P(PerThousand, PacketLoss, ::testing::Values(10, 50, 200));

class Restart : public Loopback {
 protected:
  FakeRigAddresses addresses() const override { return {"127.0.4.1", "127.0.4.2", "RESTART-L", "RESTART-R"}; }
};

TEST_F(Restart, ReportsTheLossReconnectsAndPairsAgain) {
  ChildProcess left = serve(addresses(), source_, "left");
  ChildProcess right = serve(addresses(), source_, "right");
  ASSERT_TRUE(left.running()) << left.output();
  ASSERT_TRUE(right.running()) << right.output();
  auto camera = AravisStereoCamera::open(loopback_config(addresses()));
  ASSERT_TRUE(camera) << camera.error().message;
  ASSERT_TRUE((*camera)->start());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE((*camera)->receive(5s)) << "pair " << i << " before the restart";

  right.kill_hard();
  bool reported = false;
  for (int i = 0; i < 100 && !reported; ++i) {
    auto pair = (*camera)->receive(100ms);
    reported = (*camera)->state(Side::kRight) == ConnectionState::kLost &&
               (!pair && pair.error().code == hal::ErrorCode::kDisconnected);
  }
  ASSERT_TRUE(reported) << "the right camera's loss was not reported";
  EXPECT_EQ((*camera)->state(Side::kLeft), ConnectionState::kStreaming);

  right = serve(addresses(), source_, "right");
  ASSERT_TRUE(right.running()) << right.output();
  // The issue's requirement: streaming resumes within 3 s of the camera's return.
  const auto back = std::chrono::steady_clock::now();
  auto resumed = (*camera)->receive(3s);
  ASSERT_TRUE(resumed) << resumed.error().message;
  std::printf("first pair %.0f ms after the camera came back\n",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - back).count());
  EXPECT_EQ((*camera)->state(Side::kRight), ConnectionState::kStreaming);
  for (int i = 0; i < 5; ++i) {
    auto pair = (*camera)->receive(5s);
    ASSERT_TRUE(pair) << pair.error().message;
    EXPECT_EQ(pair->left.stamps.device.ticks, pair->right.stamps.device.ticks);
    EXPECT_TRUE(identical_to_source(pair->right, true, full_frame()));
  }
  const RigStatistics statistics = (*camera)->rig_statistics();
  EXPECT_GE(statistics.right.losses, 1u);
  EXPECT_GE(statistics.right.reconnects, 1u);
  EXPECT_EQ(statistics.left.losses, 0u);
  (*camera)->stop();
}

class BadConfiguration : public Loopback {
 protected:
  FakeRigAddresses addresses() const override { return {"127.0.5.1", "127.0.5.2", "BAD-L", "BAD-R"}; }
  std::string open_error(const StereoRigConfig& config) {
    auto camera = AravisStereoCamera::open(config);
    if (camera) return "(opened)";
    EXPECT_EQ(camera.error().code == hal::ErrorCode::kConfig ||
                  camera.error().code == hal::ErrorCode::kDisconnected,
              true);
    std::printf("refused as expected: %s\n", camera.error().message.c_str());
    return camera.error().message;
  }
};

TEST_F(BadConfiguration, EachRefusalNamesTheCameraAndTheValue) {
  ChildProcess server = serve(addresses(), source_, "both");
  ASSERT_TRUE(server.running()) << server.output();
  const StereoRigConfig good = loopback_config(addresses());

  StereoRigConfig config = good;
  config.left.id = "NO-SUCH-CAMERA";
  std::string message = open_error(config);
  EXPECT_NE(message.find("left camera 'NO-SUCH-CAMERA'"), std::string::npos) << message;
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
  EXPECT_NE(message.find("serial BAD-R"), std::string::npos) << "the visible cameras are listed: " << message;

  config = good;
  config.right.pixel_format = "YUV422Packed";
  message = open_error(config);
  EXPECT_NE(message.find("right camera 'BAD-R'"), std::string::npos) << message;
  EXPECT_NE(message.find("pixel format 'YUV422Packed'"), std::string::npos) << message;

  config = good;
  config.left.pixel_format = "RGB8";  // offered by the camera, but no hal format carries it
  message = open_error(config);
  EXPECT_NE(message.find("left camera 'BAD-L'"), std::string::npos) << message;
  EXPECT_NE(message.find("pixel format 'RGB8'"), std::string::npos) << message;

  config = good;
  config.left.roi = Roi{2000, 0, 200, 100};
  message = open_error(config);
  EXPECT_NE(message.find("left camera 'BAD-L'"), std::string::npos) << message;
  EXPECT_NE(message.find("ROI 200x100+2000+0"), std::string::npos) << message;
  EXPECT_NE(message.find("out of range"), std::string::npos) << message;

  config = good;
  config.right.frame_rate_hz = 100000.0;
  message = open_error(config);
  EXPECT_NE(message.find("right camera 'BAD-R'"), std::string::npos) << message;
  EXPECT_NE(message.find("frame rate 100000 Hz"), std::string::npos) << message;
}

class MissingCamera : public Loopback {
 protected:
  FakeRigAddresses addresses() const override { return {"127.0.7.1", "127.0.7.2", "MISSING-L", "MISSING-R"}; }
};

TEST_F(MissingCamera, AMissingSecondCameraIsNamed) {
  ChildProcess server = serve(addresses(), source_, "left");
  ASSERT_TRUE(server.running()) << server.output();
  auto camera = AravisStereoCamera::open(loopback_config(addresses()));
  ASSERT_FALSE(camera);
  EXPECT_NE(camera.error().message.find("right camera 'MISSING-R'"), std::string::npos)
      << camera.error().message;
  EXPECT_NE(camera.error().message.find("not found"), std::string::npos) << camera.error().message;
}

}  // namespace
}  // namespace ravon::aravis::testing
