// The feed's thread on a scripted source: every sample into the history, the refused ones counted, a stamp
// jump or a step back recorded as a gap that no prior crosses, and the health it reports.
#include "odometry_input/odometry_feed.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "drivers/dds/host_clock.hpp"
#include "odometry_input/prior_builder.hpp"
#include "scripted_odometry.hpp"

namespace ravon::odometry_input {
namespace {

using namespace std::chrono_literals;
using testing::at_period;
using testing::line_sample;
using testing::ScriptedSource;

bool wait_until_ended(const OdometryFeed& feed) {
  for (int i = 0; i < 500; ++i) {
    if (feed.statistics().finished) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

TEST(OdometryFeed, WritesEverySampleAndRecordsTheGaps) {
  auto source = std::make_unique<ScriptedSource>();
  for (std::int64_t k = 0; k <= 100; ++k) source->add(line_sample(k));
  source->add(hal::Error{hal::ErrorCode::kInvalidData, "the mapper refused a DSP time"});
  source->add(line_sample(100));  // not after the newest: the history refuses it
  source->add(hal::Error{hal::ErrorCode::kTimeout, "nothing yet"});
  // 0.5 s without odometry, then a stream that starts again at the identity (as a restarted node's).
  for (std::int64_t k = 150; k <= 300; ++k) {
    hal::OdometrySample s = line_sample(k);
    s.pose.x -= line_sample(150).pose.x;
    source->add(s);
  }
  auto feed = OdometryFeed::start(std::move(source), {});
  ASSERT_TRUE(feed) << feed.error().message;
  ASSERT_TRUE((*feed)->wait_for(at_period(300), 5s));
  ASSERT_TRUE(wait_until_ended(**feed));

  const FeedStatistics s = (*feed)->statistics();
  EXPECT_EQ(s.samples, 101u + 151u);
  EXPECT_EQ(s.rejected, 2u);
  EXPECT_EQ(s.gaps, 1u);
  EXPECT_TRUE(s.finished);
  EXPECT_EQ((*feed)->history().pushed(), s.samples);

  const auto gap = (*feed)->gap_between(at_period(90), at_period(160));
  ASSERT_TRUE(gap);
  EXPECT_EQ(gap->last_before.ns, at_period(100).ns);
  ASSERT_TRUE(gap->first_after);
  EXPECT_EQ(gap->first_after->ns, at_period(150).ns);
  EXPECT_STREQ(gap->cause, "stamp jump");
  EXPECT_FALSE((*feed)->gap_between(at_period(160), at_period(170)));
  EXPECT_FALSE((*feed)->gap_between(at_period(10), at_period(99)));

  const PriorBuilder builder(feed->get(), Eigen::Isometry3d::Identity());
  EXPECT_EQ(builder.build(at_period(90), at_period(160)).reason, NoPrior::kGap);
  const FramePrior after = builder.build(at_period(160), at_period(170));
  ASSERT_EQ(after.reason, NoPrior::kNone) << to_string(after.reason);
  EXPECT_NEAR(after.delta->forward_m, testing::kSpeed * 0.1, 1e-9);

  const FeedHealth health = (*feed)->health(drivers::dds::host_now());
  EXPECT_EQ(health.state, FeedState::kEnded) << to_string(health.state);
  ASSERT_TRUE(health.last_gap);
}

TEST(OdometryFeed, StampsThatGoBackAreAGapUntilTheyPassTheNewestKeptOne) {
  // The system clock steps back by 0.5 s after sample 100 while the vehicle drives on: the stamps from 51
  // to 100 come again, now for 0.5 s later poses.
  auto source = std::make_unique<ScriptedSource>();
  for (std::int64_t k = 0; k <= 100; ++k) source->add(line_sample(k));
  for (std::int64_t k = 101; k <= 200; ++k) {
    hal::OdometrySample s = line_sample(k);
    s.stamps.system = at_period(static_cast<double>(k - 50));
    source->add(s);
  }
  auto feed = OdometryFeed::start(std::move(source), {});
  ASSERT_TRUE(feed) << feed.error().message;
  ASSERT_TRUE(wait_until_ended(**feed));

  const FeedStatistics s = (*feed)->statistics();
  EXPECT_EQ(s.samples, 101u + 50u);
  EXPECT_EQ(s.rejected, 50u);
  EXPECT_EQ(s.gaps, 1u);
  const auto gap = (*feed)->gap_between(at_period(99), at_period(102));
  ASSERT_TRUE(gap);
  EXPECT_STREQ(gap->cause, "stamp went back");
  EXPECT_EQ(gap->last_before.ns, at_period(51).ns);
  ASSERT_TRUE(gap->first_after);
  EXPECT_EQ(gap->first_after->ns, at_period(101).ns);

  // A frame stamped after the step maps into the history's past, and one across the step's end would get
  // 0.5 s of driving as one frame's motion: neither gets a prior.
  const PriorBuilder builder(feed->get(), Eigen::Isometry3d::Identity());
  EXPECT_EQ(builder.build(at_period(60), at_period(70)).reason, NoPrior::kGap);
  EXPECT_EQ(builder.build(at_period(95), at_period(105)).reason, NoPrior::kGap);
  const FramePrior after = builder.build(at_period(110), at_period(120));
  ASSERT_EQ(after.reason, NoPrior::kNone) << to_string(after.reason);
  EXPECT_NEAR(after.delta->forward_m, testing::kSpeed * 0.1, 1e-9);
  EXPECT_EQ(builder.build(at_period(20), at_period(30)).reason, NoPrior::kNone);
}

TEST(OdometryFeed, ReportsWaitingOkSilentAndAFlaggedGap) {
  FeedConfig config;
  config.silent_after_ns = 200'000'000;
  config.gap_flag_hold_ns = 1'000'000'000;
  // A source that never ends: its script runs dry into timeouts.
  class Endless final : public OdometrySource {
   public:
    explicit Endless(ScriptedSource& script) : script_(script) {}
    hal::Result<hal::OdometrySample> next(std::chrono::milliseconds timeout) override {
      auto next = script_.next(timeout);
      if (!next && next.error().code == hal::ErrorCode::kEndOfStream) {
        std::this_thread::sleep_for(timeout);
        return hal::make_error(hal::ErrorCode::kTimeout, "nothing");
      }
      return next;
    }
    drivers::dds::TimeHealth time_health(hal::SystemTime now) const override {
      return script_.time_health(now);
    }

   private:
    ScriptedSource& script_;
  };
  ScriptedSource script;
  auto feed = OdometryFeed::start(std::make_unique<Endless>(script), config);
  ASSERT_TRUE(feed) << feed.error().message;
  const auto now = [] { return drivers::dds::host_now(); };
  EXPECT_EQ((*feed)->health(now()).state, FeedState::kWaiting);

  for (std::int64_t k = 0; k <= 10; ++k) script.add(line_sample(k));
  ASSERT_TRUE((*feed)->wait_for(at_period(10), 5s));
  EXPECT_EQ((*feed)->health(now()).state, FeedState::kOk);
  const hal::HostTime arrived = now();
  EXPECT_EQ((*feed)->health({arrived.ns + 300'000'000}).state, FeedState::kSilent);

  for (std::int64_t k = 50; k <= 60; ++k) script.add(line_sample(k));  // after a 0.4 s jump
  ASSERT_TRUE((*feed)->wait_for(at_period(60), 5s));
  const FeedHealth flagged = (*feed)->health(now());
  EXPECT_EQ(flagged.state, FeedState::kGap) << to_string(flagged.state);
  ASSERT_TRUE(flagged.last_gap && flagged.last_gap->resumed_at);
  EXPECT_EQ((*feed)->health({flagged.last_gap->resumed_at->ns + 1'100'000'000}).state, FeedState::kSilent);
  (*feed)->stop();
  EXPECT_FALSE((*feed)->wait_for(at_period(100), 10ms));
}

}  // namespace
}  // namespace ravon::odometry_input
