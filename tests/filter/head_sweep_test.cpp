// The cameras on the simulated pan/tilt unit, panning +-30 degrees at 0.2 Hz over track20 (issue 23), through
// the unit's CAN frames, its decoder, the clock mapper and the head-pose history: the unit's chain and timing
// add nothing measurable to the drift (the control with the simulator's true head pose drifts the same); a
// constant offset of the unit's clock is mapped away; a timing error on purpose, and taking the last sample
// before the exposure instead of interpolating at its middle, turn into vehicle rotation error; and at 25 %
// disturbers the gate still finds the wrong flow. About 40 s in a RelWithDebInfo build on the 2-core VM.
#include <gtest/gtest.h>

#include <cstdint>

#include "sweep_run.hpp"

namespace {

using ravon::sweep::CellResult;
using ravon::sweep::HeadLookup;
using ravon::sweep::ModeResult;
using ravon::sweep::RunOptions;

constexpr std::uint64_t kSeed = 1;

ModeResult run(double coverage, HeadLookup lookup = HeadLookup::kInterpolated, double lag_ms = 0,
               std::uint64_t clock_offset_us = ravon::mocks::sim::HeadConfig{}.clock_offset_us,
               int width = 320, int height = 240) {
  RunOptions options;
  options.scenario = ravon::mocks::sim::Scenario::kTrack20;
  options.seed = kSeed;
  options.coverage = coverage;
  options.width = width;
  options.height = height;
  options.head.profile = ravon::mocks::sim::HeadProfile::kSinusoid;
  options.head.stamp_lag_ns = static_cast<std::int64_t>(lag_ms * 1e6);
  options.head.clock_offset_us = clock_offset_us;
  options.head_lookup = lookup;
  auto cell = ravon::sweep::run_cell(options);
  EXPECT_TRUE(cell) << (cell ? "" : cell.error().message);
  return cell ? cell->on : ModeResult{};
}

class MovingHeadSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { interpolated_ = new ModeResult(run(0)); }
  static void TearDownTestSuite() { delete interpolated_; }
  static ModeResult* interpolated_;
};
ModeResult* MovingHeadSweep::interpolated_ = nullptr;

TEST_F(MovingHeadSweep, TheUnitsChainAndTimingAddNothingToTheTrueHeadPosesDrift) {
  const ModeResult truth = run(0, HeadLookup::kTruth);
  ASSERT_GT(interpolated_->frames, 100);
  EXPECT_EQ(interpolated_->failures, 0);
  // The first frame only: the unit's first sample, mapped with its arrival jitter, comes just after it.
  EXPECT_LE(interpolated_->head_missing_frames, 1);
  EXPECT_NEAR(interpolated_->end_drift_percent, truth.end_drift_percent,
              0.1 * truth.end_drift_percent + 0.02);
  EXPECT_NEAR(interpolated_->ate_deg, truth.ate_deg, 0.1 * truth.ate_deg + 0.02);
}

TEST_F(MovingHeadSweep, AConstantOffsetOfTheUnitsClockIsMappedAway) {
  const ModeResult shifted = run(0, HeadLookup::kInterpolated, 0, 1'234'567);
  EXPECT_NEAR(shifted.end_drift_percent, interpolated_->end_drift_percent, 0.01);
  EXPECT_NEAR(shifted.ate_deg, interpolated_->ate_deg, 0.01);
}

TEST_F(MovingHeadSweep, ATimingErrorAndTheLastSampleBeforeTheExposureTurnIntoVehicleRotationError) {
  const ModeResult late = run(0, HeadLookup::kInterpolated, 20);
  // 20 ms at up to 38 degrees/s: up to 0.75 degree of heading, which the vehicle's poses carry.
  EXPECT_GT(late.ate_deg, interpolated_->ate_deg + 0.15);
  // The unit samples out of step with the cameras: its last sample before an exposure's middle is 5 ms old.
  const ModeResult last_before = run(0, HeadLookup::kLastBefore);
  EXPECT_GT(last_before.ate_deg, interpolated_->ate_deg + 0.05);
  EXPECT_GT(last_before.rpe1_deg, 1.1 * interpolated_->rpe1_deg);
  EXPECT_GT(last_before.end_drift_percent, interpolated_->end_drift_percent);
}

TEST(MovingHeadGate, At25PercentTheGateFindsTheWrongFlowAtFullSize) {
  const ModeResult disturbed =
      run(0.25, HeadLookup::kInterpolated, 0, ravon::mocks::sim::HeadConfig{}.clock_offset_us, 640, 480);
  EXPECT_EQ(disturbed.failures, 0);
  EXPECT_GE(disturbed.recall(), 0.95);
  EXPECT_GE(disturbed.precision(), 0.90);
  EXPECT_LT(disturbed.end_drift_percent, 1.0);
}

}  // namespace
