// End to end on a scripted drive: wheel samples -> DSP frames on the mock bus (with garbage, a gap
// and a corrupted frame) -> decoder -> kinematics. The odometry's error against the true path must be
// what the configured slip predicts, to within what quantisation allows.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "drivers/can/dsp_decoder.hpp"
#include "drivers/can/wheel_odometry.hpp"
#include "mocks/can/dsp_emitter.hpp"
#include "mocks/can/scripted_can_bus.hpp"

using namespace std::chrono_literals;
using ravon::drivers::can::DspDecoder;
using ravon::drivers::can::SteeringMode;
using ravon::drivers::can::WheelGeometry;
using ravon::drivers::can::WheelOdometry;
using ravon::hal::Pose2;
using ravon::hal::WheelSample;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSteeringQuantum = 0.001;  // the protocol's steering resolution
constexpr double kSpeed = 1.5;
constexpr double kRate = 100;
constexpr double kStraight = 5.0;
constexpr double kRadius = 8.0;
constexpr double kTurn = kPi / 2;

const WheelGeometry kGeometry{.mode = SteeringMode::kFourWheelSteering,
                              .wheel_radius_m = 0.32,
                              .ticks_per_revolution = 2048,
                              .wheelbase_m = 1.6,
                              .track_m = 1.2,
                              .effective_track_m = 1.2};

double metres_per_tick() {
  return 2 * kPi * kGeometry.wheel_radius_m / kGeometry.ticks_per_revolution;
}

// The end of the path: a straight of `scale` * kStraight, then a left circle of kRadius turning by
// `scale` * kTurn (scale 1 is the true path).
Pose2 path_end(double scale) {
  const double straight = scale * kStraight;
  const double angle = scale * kTurn;
  return {.x = straight + kRadius * std::sin(angle), .y = kRadius * (1 - std::cos(angle)), .yaw = angle};
}

struct Drive {
  std::vector<WheelSample> samples;
  double true_length_m = 0;
};

// Wheels roll 1/(1 - slip) times the ground distance; encoders count whole ticks (floor).
Drive scripted_drive(double slip) {
  Drive drive;
  drive.true_length_m = kStraight + kRadius * kTurn;
  const double half_base = kGeometry.wheelbase_m / 2, half_track = kGeometry.track_m / 2;
  const std::array<std::array<double, 2>, 4> positions{{{half_base, half_track},
                                                        {half_base, -half_track},
                                                        {-half_base, half_track},
                                                        {-half_base, -half_track}}};
  std::array<double, 4> rolled{};
  const double step = kSpeed / kRate;
  const auto steps = static_cast<int>(std::ceil(drive.true_length_m / step));
  const std::uint64_t dsp_start_us = (1ULL << 32) - 2'000'000;  // the DSP clock wraps 2 s in
  for (int i = 0; i <= steps; ++i) {
    const double s = std::min(i * step, drive.true_length_m);
    const double ds = i == 0 ? 0.0 : s - std::min((i - 1) * step, drive.true_length_m);
    const double curvature = s > kStraight ? 1.0 / kRadius : 0.0;
    WheelSample sample;
    sample.sequence = static_cast<std::uint32_t>(i);
    sample.stamps.device = {.ticks = (dsp_start_us + static_cast<std::uint64_t>(i) * 10'000) & 0xFFFFFFFFULL,
                            .ticks_per_second = 1'000'000,
                            .counter_bits = 32};
    sample.stamps.host_arrival.ns = 1'767'225'600'000'000'000 + i * 10'000'000LL + 1'500'000;
    for (std::size_t w = 0; w < 4; ++w) {
      const double x = positions[w][0], y = positions[w][1];
      const double along = 1 - curvature * y, across = curvature * x;  // per metre of the vehicle origin
      rolled[w] += std::hypot(along, across) * ds / (1 - slip);
      sample.ticks[w] = static_cast<std::int64_t>(std::floor(rolled[w] / metres_per_tick()));
      sample.steering_rad[w] = std::atan2(across, along);
    }
    drive.samples.push_back(sample);
  }
  return drive;
}

struct Outcome {
  std::vector<ravon::hal::OdometrySample> poses;
  ravon::drivers::can::DspDecoderStatistics decoder;
};

Outcome run_through_the_stack(const Drive& drive, std::size_t corrupted_sample) {
  ravon::mocks::can::ScriptedCanBus bus;
  EXPECT_TRUE(bus.start());
  ravon::mocks::can::DspEmitter emitter(bus);
  for (std::size_t i = 0; i < drive.samples.size(); ++i) {
    if (i % 50 == 25)
      bus.push_garbage(3, static_cast<std::uint32_t>(i), drive.samples[i].stamps.host_arrival);
    if (i == 200) bus.push_gap();
    if (i == corrupted_sample) {
      auto frames = ravon::drivers::can::dsp::encode_sample(drive.samples[i]);
      frames[1].data[2] ^= 0x10;
      bus.push_burst(frames);
      continue;
    }
    emitter.emit(drive.samples[i]);
  }
  bus.finish();

  Outcome outcome;
  DspDecoder decoder;
  auto odometry = *WheelOdometry::create(kGeometry);
  for (;;) {
    const auto frame = bus.receive(100ms);
    if (!frame && frame.error().code == ravon::hal::ErrorCode::kEndOfStream) break;
    if (!frame) continue;  // the gap
    if (const auto result = decoder.push(*frame); result.sample)
      outcome.poses.push_back(odometry.update(*result.sample));
  }
  outcome.decoder = decoder.statistics();
  return outcome;
}

double position_error(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// What quantisation alone allows: one tick of distance, and a heading drift of one steering quantum
// per wheelbase driven, turned into lateral error over the path.
double quantisation_bound(double length_m) {
  const double heading = kSteeringQuantum * length_m / kGeometry.wheelbase_m;
  return 2 * metres_per_tick() + 0.5 * heading * length_m;
}

}  // namespace

TEST(CanEndToEnd, WithoutSlipTheErrorIsQuantisationOnly) {
  const Drive drive = scripted_drive(0.0);
  const Outcome outcome = run_through_the_stack(drive, 120);
  ASSERT_EQ(outcome.poses.size(), drive.samples.size() - 1);  // the corrupted sample
  EXPECT_EQ(outcome.decoder.missed_samples, 1U);
  EXPECT_EQ(outcome.decoder.rejected_by(ravon::drivers::can::dsp::Rejection::kBadChecksum), 1U);
  EXPECT_EQ(outcome.decoder.time_wraps, 1U);

  const auto& end = outcome.poses.back();
  const double error = position_error(end.pose, path_end(1.0));
  std::printf(
      "no slip: path %.2f m, end-point error %.4f m (quantisation bound %.4f m), yaw error %.5f rad\n",
      drive.true_length_m, error, quantisation_bound(drive.true_length_m),
      std::remainder(end.pose.yaw - kTurn, 2 * kPi));
  EXPECT_LT(error, quantisation_bound(drive.true_length_m));
  EXPECT_NEAR(end.distance_m, drive.true_length_m,
              2 * metres_per_tick() + kSteeringQuantum * drive.true_length_m);
  // The lost sample lost no motion: ticks are cumulative, so the next sample carries it.
  EXPECT_EQ(end.stamps.device, drive.samples.back().stamps.device);
  EXPECT_GT(end.stamps.host_arrival.ns, drive.samples.back().stamps.host_arrival.ns);
}

TEST(CanEndToEnd, SlipShowsAsTheErrorItPredicts) {
  for (const double slip : {0.03, 0.10}) {
    const Drive drive = scripted_drive(slip);
    const Outcome outcome = run_through_the_stack(drive, 300);
    ASSERT_FALSE(outcome.poses.empty());
    const auto& end = outcome.poses.back();
    // Slipping wheels roll 1/(1 - slip) times too far with the steering of the true path: the odometry
    // believes a straight that much longer and a turn through that much more angle.
    const Pose2 believed = path_end(1 / (1 - slip));
    const Pose2 truth = path_end(1.0);
    const double predicted_error = position_error(believed, truth);
    const double error = position_error(end.pose, truth);
    std::printf(
        "slip %.2f: end-point error %.4f m, predicted from the slip %.4f m, distance %.3f m of %.3f m\n",
        slip, error, predicted_error, end.distance_m, drive.true_length_m);
    EXPECT_NEAR(error, predicted_error, quantisation_bound(drive.true_length_m / (1 - slip)));
    EXPECT_LT(position_error(end.pose, believed), quantisation_bound(drive.true_length_m / (1 - slip)));
    EXPECT_NEAR(end.distance_m, drive.true_length_m / (1 - slip), 2 * metres_per_tick() + 0.02);
  }
}
