#include "timesync/chrony_tracking.hpp"

#include <gtest/gtest.h>

#include "timesync/chrony_monitor.hpp"

namespace ravon::timesync {
namespace {

// As chronyc 4.3 printed it for a client of a `local stratum 8` server on this machine.
constexpr const char* kSynchronisedLine =
    "7F000001,127.0.0.1,9,1797222277.676773575,-0.000001038,0.000000014,0.000000265,0.027,0.001,0.065,"
    "0.000004297,0.000001235,0.3,Normal\n";
constexpr const char* kUnsynchronisedLine =
    "00000000,,0,0.000000000,0.000000000,0.000000000,0.000000000,0.000,0.000,"
    "0.000,1.000000000,1.000000000,0.0,Not synchronised";

TEST(ChronyTracking, ParsesEveryField) {
  auto t = parse_chrony_tracking(kSynchronisedLine);
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->reference_id, 0x7F000001u);
  EXPECT_EQ(t->reference_name, "127.0.0.1");
  EXPECT_EQ(t->stratum, 9);
  EXPECT_DOUBLE_EQ(t->reference_time_s, 1797222277.676773575);
  EXPECT_DOUBLE_EQ(t->system_offset_s, -0.000001038);
  EXPECT_DOUBLE_EQ(t->rms_offset_s, 0.000000265);
  EXPECT_DOUBLE_EQ(t->frequency_ppm, 0.027);
  EXPECT_DOUBLE_EQ(t->root_dispersion_s, 0.000001235);
  EXPECT_DOUBLE_EQ(t->update_interval_s, 0.3);
  EXPECT_EQ(t->leap, LeapStatus::kNormal);
}

TEST(ChronyTracking, NamesTheFieldThatDoesNotParse) {
  auto wrong = parse_chrony_tracking("7F000001,x,9,abc,0,0,0,0,0,0,0,0,0,Normal");
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().message.find("reference time"), std::string::npos);
  auto short_line = parse_chrony_tracking("506 Cannot talk to daemon");
  ASSERT_FALSE(short_line);
  EXPECT_NE(short_line.error().message.find("expected 14 fields"), std::string::npos);
}

TEST(ChronyHealth, SynchronisedWithinTheBoundAllowsFusion) {
  auto t = parse_chrony_tracking(kSynchronisedLine);
  ASSERT_TRUE(t);
  ChronyMonitorConfig config;
  config.max_error_s = 0.001;
  config.max_update_age_s = 5;
  const SyncHealth health = assess(*t, t->reference_time_s + 1.0, config);
  EXPECT_EQ(health.state, SyncState::kSynchronised) << health.message;
  EXPECT_TRUE(health.fusion_allowed());
  EXPECT_NEAR(health.error_bound_s, 0.000001038 + 0.000004297 / 2 + 0.000001235, 1e-12);
  EXPECT_NEAR(health.update_age_s, 1.0, 1e-6);
}

TEST(ChronyHealth, DegradesWhenStaleOutOfBoundOrUnsynchronised) {
  auto t = parse_chrony_tracking(kSynchronisedLine);
  ASSERT_TRUE(t);
  ChronyMonitorConfig config;
  config.max_update_age_s = 5;
  EXPECT_EQ(assess(*t, t->reference_time_s + 6.0, config).state, SyncState::kStale);
  config.max_error_s = 1e-6;
  const SyncHealth out = assess(*t, t->reference_time_s + 1.0, config);
  EXPECT_EQ(out.state, SyncState::kOutOfBound);
  EXPECT_FALSE(out.fusion_allowed());

  auto none = parse_chrony_tracking(kUnsynchronisedLine);
  ASSERT_TRUE(none) << none.error().message;
  EXPECT_EQ(none->leap, LeapStatus::kNotSynchronised);
  EXPECT_EQ(assess(*none, 1e9, config).state, SyncState::kNotSynchronised);
}

TEST(ChronyMonitor, ReportsAMissingChronycWithoutCrashing) {
  ChronyMonitorConfig config;
  config.chronyc = "/nonexistent/chronyc";
  const SyncHealth health = ChronyMonitor(config).check();
  EXPECT_EQ(health.state, SyncState::kError);
  EXPECT_NE(health.message.find("cannot run chronyc"), std::string::npos) << health.message;
  EXPECT_FALSE(health.fusion_allowed());
}

}  // namespace
}  // namespace ravon::timesync
