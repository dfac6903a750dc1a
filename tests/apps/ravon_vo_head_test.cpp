// ravon-vo with its cameras on a moving pan/tilt head (issue 23): the simulated world's unit through its CAN
// frames into the head feed, each frame's extrinsics at its exposure's mid-time, against the same drive with
// the head fixed; and the head's columns in frames.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "frame_log.hpp"
#include "odometry_input/head_source.hpp"
#include "pipeline/stop_signal.hpp"
#include "pipeline_run.hpp"
#include "pose_collector.hpp"
#include "rig/rig_config.hpp"
#include "rig_setup.hpp"

namespace ravon::apps {
namespace {

using testing::PoseCollector;

// The example sim rig (apps/rig/examples/sim.yaml) at a quarter of the pixels, with `head` under source.
std::string sim_rig_text(const std::string& head) {
  return "name: sim-head\n"
         "source:\n"
         "  kind: sim\n"
         "  scenario: track20\n"
         "  seed: 1\n"
         "  coverage: 0\n"
         "  width: 320\n"
         "  height: 240\n"
         "  frame_rate_hz: 10\n" +
         head +
         "can: {backend: mock}\n"
         "wheels: {mode: four_wheel, wheel_radius_m: 0.32, ticks_per_revolution: 2048, wheelbase_m: 1.6, "
         "track_m: 1.2}\n"
         "time: {camera_latency_ms: 4.0, dsp_latency_ms: 1.5, ptu_latency_ms: 1.0, pairing_wait_ms: 50}\n"
         "vo: {ransac: {hypotheses: 256, seed: 42}}\n";
}

rig::RigConfig rig_of(const std::string& head) {
  auto rig = rig::parse_rig(sim_rig_text(head), "sim-head.yaml", std::filesystem::temp_directory_path());
  EXPECT_TRUE(rig) << rig.error().message;
  if (!rig) return {};
  // The pipeline tests' small world: the field of view of the full-size one.
  rig->source.sim.rig.fx = rig->source.sim.rig.fy = 250;
  return *rig;
}

struct Drive {
  std::vector<PoseRecord> records;
  RunSummary summary;
  double drift = 0;     // end-point error of the vehicle pose over the distance driven
  double distance = 0;  // along the true path, m
};

// The simulated cameras starting `skipped` frames after the wheels' DSP and the unit, as on a vehicle, with
// their first pair arriving `delay` late, as the bench's first pair after the stream starts does (up to
// 85 ms): the camera clock's mapping begins on that one arrival.
class LateCameraStart final : public FrameSource {
 public:
  LateCameraStart(std::unique_ptr<FrameSource> source, int skipped, std::chrono::milliseconds delay)
      : source_(std::move(source)), skipped_(skipped), delay_ns_(std::chrono::nanoseconds(delay).count()) {}
  const hal::StereoCalibration& calibration() const override { return source_->calibration(); }
  TruthFrame truth_frame() const override { return source_->truth_frame(); }
  std::size_t frame_count() const override {
    return source_->frame_count() - static_cast<std::size_t>(skipped_);
  }
  std::string description() const override { return source_->description(); }
  SourceClock clock() const override { return source_->clock(); }
  const mocks::sim::WheelSimulator* simulated_wheels() const override { return source_->simulated_wheels(); }
  const mocks::sim::HeadSimulator* simulated_head() const override { return source_->simulated_head(); }
  const hal::PanTiltChain* simulated_head_chain() const override { return source_->simulated_head_chain(); }
  hal::Result<SourceFrame> next() override {
    for (; skipped_ > 0; --skipped_) {
      if (auto frame = source_->next(); !frame) return frame;
    }
    auto frame = source_->next();
    if (frame && first_) {
      first_ = false;
      frame->stereo.left.stamps.host_arrival.ns += delay_ns_;
      frame->stereo.right.stamps.host_arrival.ns += delay_ns_;
    }
    return frame;
  }

 private:
  std::unique_ptr<FrameSource> source_;
  int skipped_;
  std::int64_t delay_ns_;
  bool first_ = true;
};

struct LateStart {
  int skipped = 0;
  std::chrono::milliseconds delay{0};
  // The unit's reports from this far into the drive on (its adapter starting late): the first frames come
  // before its first report.
  std::chrono::milliseconds unit_from{0};
};

// The unit's feed again, with its reports from `from` into the drive on.
void start_unit_late(const rig::RigConfig& rig, odometry_input::HeadTiming timing,
                     std::chrono::milliseconds from, Setup& setup) {
  const std::vector<hal::HeadJointSample>& samples = setup.frames->simulated_head()->samples();
  // The unit reports from before the drive on; the simulated DSP begins with it.
  const std::int64_t drive_ns = setup.frames->simulated_wheels()->samples().front().stamps.host_arrival.ns;
  const std::int64_t from_ns = drive_ns + std::chrono::nanoseconds(from).count();
  const auto first = std::find_if(samples.begin(), samples.end(), [&](const hal::HeadJointSample& s) {
    return s.stamps.host_arrival.ns >= from_ns;
  });
  const std::span<const hal::HeadJointSample> later(first, samples.end());
  auto unit = odometry_input::sim_ptu_source(later, rig.time.ptu_clock);
  ASSERT_TRUE(unit) << unit.error().message;
  auto feed =
      odometry_input::HeadFeed::start(std::move(*unit), odometry_input::head_feed_config_of(later.size()));
  ASSERT_TRUE(feed) << feed.error().message;
  auto head = std::make_unique<odometry_input::HeadExtrinsics>(&(*feed)->history(),
                                                               *setup.frames->simulated_head_chain(), timing);
  setup.options.head = head.get();
  setup.options.head_feed = feed->get();
  setup.head = std::move(head);
  setup.head_feed = std::move(*feed);
}

// `ignore_head`: the control, which takes the moving cameras for fixed ones at zero angles.
Drive drive(const rig::RigConfig& rig, odometry_input::HeadTiming timing, bool ignore_head = false,
            std::optional<LateStart> late_start = std::nullopt) {
  pipeline::clear_stop_request();
  Drive d;
  auto setup = open_rig(rig, std::nullopt, timing);
  EXPECT_TRUE(setup) << setup.error().message;
  if (!setup) return d;
  if (ignore_head) setup->options.head = nullptr;
  if (late_start && late_start->unit_from.count() > 0) {
    start_unit_late(rig, timing, late_start->unit_from, *setup);
    if (::testing::Test::HasFatalFailure()) return d;
  }
  if (late_start) {
    setup->frames =
        std::make_unique<LateCameraStart>(std::move(setup->frames), late_start->skipped, late_start->delay);
  }
  PoseCollector sink;
  auto result = run_pipeline(*setup->frames, &*setup->priors, setup->feed.get(), setup->options, sink);
  EXPECT_TRUE(result) << result.error().message;
  if (!result) return d;
  d.summary = *result;
  d.records = std::move(sink.records);
  if (d.records.size() < 2 || !d.records.front().truth) return d;
  const Eigen::Isometry3d origin = d.records.front().truth->inverse();
  for (std::size_t i = 1; i < d.records.size(); ++i) {
    d.distance += (d.records[i].truth->translation() - d.records[i - 1].truth->translation()).norm();
  }
  const Eigen::Isometry3d truth = origin * *d.records.back().truth;
  d.drift = (d.records.back().vehicle_pose.translation() - truth.translation()).norm() / d.distance;
  return d;
}

TEST(RavonVoMovingHead, FollowsAPanningHeadAsCloseAsAFixedOne) {
  const rig::RigConfig fixed_rig = rig_of("");
  const rig::RigConfig moving_rig =
      rig_of("  head: {profile: sinusoid, pan_amplitude_deg: 30, pan_frequency_hz: 0.2}\n");
  ASSERT_FALSE(fixed_rig.head) << "the world's own chain, as its calibration, comes with the source";

  const Drive fixed = drive(fixed_rig, odometry_input::HeadTiming::kInterpolate);
  const Drive moving = drive(moving_rig, odometry_input::HeadTiming::kInterpolate);
  const Drive naive = drive(moving_rig, odometry_input::HeadTiming::kLastBefore);
  const Drive ignored = drive(moving_rig, odometry_input::HeadTiming::kInterpolate, true);
  ASSERT_GT(fixed.records.size(), 150u);
  ASSERT_EQ(moving.records.size(), fixed.records.size());
  ASSERT_EQ(naive.records.size(), fixed.records.size());

  for (const PoseRecord& r : fixed.records) EXPECT_FALSE(r.head) << "fixed cameras: no head";
  double max_pan = 0;
  // The drive's last frame may lie past the last sample of both the DSP and the unit (they end with the
  // drive): vision only there, with the fixed head as with the moving one.
  const std::size_t last = moving.records.size() - 1;
  for (const PoseRecord& r : moving.records) {
    ASSERT_TRUE(r.head) << r.index;
    if (r.index == 0) continue;
    const bool at_end = r.index == last && r.odometry.reason == odometry_input::NoPrior::kNotYet;
    EXPECT_EQ(r.head->status, at_end ? timesync::LookupStatus::kNotYet : timesync::LookupStatus::kPose)
        << "frame " << r.index;
    EXPECT_NE(r.odometry.reason, odometry_input::NoPrior::kNoHeadPose) << "frame " << r.index;
    max_pan = std::max(max_pan, std::abs(r.head->pan_rad));
  }
  EXPECT_GT(max_pan, 25 * mocks::sim::kRadPerDeg) << "the head swings +-30 degrees";
  EXPECT_LE(fixed.summary.vision_only, 1u);
  EXPECT_EQ(moving.summary.vision_only, fixed.summary.vision_only);
  EXPECT_EQ(fixed.summary.vo_failures, 0u);
  EXPECT_EQ(moving.summary.vo_failures, 0u);
  std::printf(
      "track20 320x240, 0 %% disturbers: drift fixed head %.3f %%, panning +-30 deg at 0.2 Hz %.3f %% "
      "(interpolated), %.3f %% (last sample before), %.3f %% (head ignored), over %.1f m\n",
      100 * fixed.drift, 100 * moving.drift, 100 * naive.drift, 100 * ignored.drift, fixed.distance);
  EXPECT_LT(fixed.drift, 0.03);
  EXPECT_LT(moving.drift, 1.5 * fixed.drift + 0.005) << "the issue's bar is 1.5 times the fixed head's";
  EXPECT_GT(ignored.drift, 3 * moving.drift) << "the control: the head's motion taken for the vehicle's";
}

// A drive with a late start against the same drive on time: no failed step, drift within the bar
// (1.5 times) and a little.
void expect_drifts_as_on_time(const Drive& on_time, const Drive& late, const char* on_time_is,
                              const char* late_is) {
  std::printf("track20 320x240, panning head: drift %.3f %% with %s, %.3f %% with %s\n", 100 * on_time.drift,
              on_time_is, 100 * late.drift, late_is);
  EXPECT_EQ(late.summary.vo_failures, 0u);
  EXPECT_LT(late.drift, 1.5 * on_time.drift + 0.005);
}

// The first frame's extrinsics orient the whole run, so its stamp must not rest on the one arrival the
// camera clock's mapping had then. The first frames wait in the time stage until the mapping is ready and go
// on stamped by it: the priors, the gate and the heads all see the stamps that mapping gives.
TEST(RavonVoMovingHead, AFirstFrameThatArrivedLateIsStampedAgainOnceTheMappingIsReady) {
  const rig::RigConfig moving_rig =
      rig_of("  head: {profile: sinusoid, pan_amplitude_deg: 30, pan_frequency_hz: 0.2}\n");
  // The cameras start half a second after the wheels and the unit (the simulated DSP begins with the drive).
  const Drive on_time = drive(moving_rig, odometry_input::HeadTiming::kInterpolate, false, LateStart{5, {}});
  const Drive late = drive(moving_rig, odometry_input::HeadTiming::kInterpolate, false,
                           LateStart{5, std::chrono::milliseconds(80)});
  ASSERT_GT(on_time.records.size(), 145u);
  ASSERT_EQ(late.records.size(), on_time.records.size()) << "no frame dropped as stamped before the first";
  EXPECT_EQ(late.summary.out_of_order, 0u);

  // The frames are exposed every 100 ms: frame 0's spacing to frame 25, against the same in the other run.
  const auto spacing = [](const Drive& d) { return d.records[25].t_ns - d.records[0].t_ns; };
  EXPECT_NEAR(static_cast<double>(spacing(late)), static_cast<double>(spacing(on_time)), 1e6)
      << "frame 0 on the ready mapping, not 80 ms late";
  EXPECT_NEAR(static_cast<double>(spacing(on_time)), 2.5e9, 1e6);
  for (std::size_t i = 1; i < late.records.size(); ++i) {
    ASSERT_GT(late.records[i].t_ns, late.records[i - 1].t_ns) << "frame " << i;
  }
  expect_drifts_as_on_time(on_time, late, "the first frame on time", "it 80 ms late");
}

// Frames exposed before the unit's first report have no head pose: the origin (the vehicle at the first
// frame) is placed through the first frame that has one and the wheels' motion between the two.
TEST(RavonVoMovingHead, FramesBeforeTheUnitsFirstReportArePlacedThroughTheNextHead) {
  const rig::RigConfig moving_rig =
      rig_of("  head: {profile: sinusoid, pan_amplitude_deg: 30, pan_frequency_hz: 0.2}\n");
  const Drive on_time = drive(moving_rig, odometry_input::HeadTiming::kInterpolate, false, LateStart{5, {}});
  // The cameras begin 500 ms into the drive, the unit's reports 650 ms into it: frames 0 and 1 before them.
  const Drive late = drive(moving_rig, odometry_input::HeadTiming::kInterpolate, false,
                           LateStart{5, {}, std::chrono::milliseconds(650)});
  ASSERT_GT(on_time.records.size(), 145u);
  ASSERT_EQ(late.records.size(), on_time.records.size()) << "every frame has its pose";
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(late.records[i].head) << i;
    EXPECT_EQ(late.records[i].head->status == timesync::LookupStatus::kPose, i >= 2) << "frame " << i;
  }
  EXPECT_LT(late.records[0].vehicle_pose.translation().norm(), 1e-9) << "the world is the vehicle at frame 0";
  // Frame 1 placed by the wheels: where the on-time run placed it, within a centimetre.
  EXPECT_LT(
      (late.records[1].vehicle_pose.translation() - on_time.records[1].vehicle_pose.translation()).norm(),
      0.01);
  expect_drifts_as_on_time(on_time, late, "the unit on time", "its first report after frame 1");
}

TEST(RavonVoMovingHead, FramesCsvGivesTheHeadsStatusAndAngles) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "ravon_vo_head_frames.csv";
  auto log = FrameLog::open(file);
  ASSERT_TRUE(log) << log.error().message;
  PoseRecord fixed;
  log->write(fixed);
  PoseRecord moving;
  moving.index = 1;
  moving.head.emplace();
  moving.head->status = timesync::LookupStatus::kPose;
  moving.head->pan_rad = 12.5 * mocks::sim::kRadPerDeg;
  moving.head->tilt_rad = -3.25 * mocks::sim::kRadPerDeg;
  log->write(moving);
  PoseRecord late = moving;
  late.index = 2;
  late.head->status = timesync::LookupStatus::kNotYet;
  late.odometry.reason = odometry_input::NoPrior::kNoHeadPose;
  log->write(late);
  ASSERT_TRUE(log->close());

  std::ifstream in(file);
  std::string header, row;
  std::getline(in, header);
  EXPECT_TRUE(header.ends_with(",receive_to_pose_ms,head,pan_deg,tilt_deg")) << header;
  std::vector<std::string> rows;
  while (std::getline(in, row)) rows.push_back(row);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[0].ends_with(",\"fixed\",,")) << rows[0];
  EXPECT_TRUE(rows[1].ends_with(",\"pose\",12.5000,-3.2500")) << rows[1];
  EXPECT_TRUE(rows[2].ends_with(",\"not yet\",12.5000,-3.2500")) << rows[2];
  EXPECT_NE(rows[2].find("\"head pose unknown\""), std::string::npos) << rows[2];
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace ravon::apps
