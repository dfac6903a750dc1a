// ravon-vo's fault rows of issue 5 on a scripted live rig, in real time:
//  (a) both cameras gone for 10 s: the pose goes on with the odometry, those poses are flagged camera_lost,
//      and the VO starts again when the cameras are back; after a short gap it tracks across instead;
//  (b) the odometry silent for 2 s: the frames go vision-only, flagged with the reason;
//  (c) the system clock steps by +-1 s: the camera clock mapper re-anchors, the frame across the step gets
//      no odometry delta, and the pose does not jump.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "outputs.hpp"
#include "pipeline/stop_signal.hpp"
#include "pipeline_run.hpp"
#include "pose_collector.hpp"
#include "ravon_vo_scripted_rig.hpp"
#include "rig_setup.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::apps {
namespace {

using namespace std::chrono_literals;
constexpr std::int64_t kSecond = 1'000'000'000;

struct LiveRun {
  std::vector<PoseRecord> records;
  RunSummary summary;
  std::vector<std::int64_t> true_ns;     // by pair sequence
  std::vector<Eigen::Isometry3d> truth;  // by pair sequence, world_from_vehicle
  std::int64_t true_of(const PoseRecord& r) const { return true_ns[r.report.sequence]; }
  // The truth of a frame relative to the first frame's.
  Eigen::Isometry3d relative_truth(const PoseRecord& r) const {
    return truth.front().inverse() * truth[r.report.sequence];
  }
};

// `also` gets every pose too.
LiveRun run_live(const testing::Faults& faults, PoseSink* also = nullptr,
                 std::chrono::milliseconds receive_timeout = 200ms) {
  pipeline::clear_stop_request();
  mocks::sim::SimConfig config;
  config.rig.width = 320;
  config.rig.height = 240;
  config.rig.fx = config.rig.fy = 250;
  config.rig.cx = 159.5;
  config.rig.cy = 119.5;
  auto world = mocks::sim::SimWorld::create(config);
  EXPECT_TRUE(world) << world.error().message;
  timesync::ClockStepSignal step_signal;
  testing::Timeline timeline(faults, &step_signal);
  auto camera = std::make_unique<testing::ScriptedCamera>(**world, timeline);
  const testing::ScriptedCamera& scripted = *camera;
  const hal::StereoCalibration calibration = (*world)->calibration();
  auto probe = vo::StereoOdometry::create(calibration);
  EXPECT_TRUE(probe);
  timeline.begin();
  auto feed = odometry_input::OdometryFeed::start(
      std::make_unique<testing::ScriptedOdometry>(**world, timeline), odometry_input::FeedConfig{});
  EXPECT_TRUE(feed) << feed.error().message;
  const odometry_input::PriorBuilder priors(feed->get(), probe->vehicle_from_camera());
  auto source = open_camera(std::move(camera), calibration, "scripted rig", receive_timeout);
  RunOptions options;
  options.camera_clock.transport_latency_ns = testing::ScriptedCamera::kLatencyNs;
  options.step_signal = &step_signal;
  options.receive_timeout = receive_timeout;
  testing::PoseCollector sink({}, also);
  auto summary = run_pipeline(*source, &priors, feed->get(), options, sink);
  (*feed)->stop();
  EXPECT_TRUE(summary) << summary.error().message;
  LiveRun run;
  run.records = std::move(sink.records);
  if (summary) run.summary = *summary;
  run.true_ns = scripted.delivered_true_ns();
  run.truth = scripted.delivered_truth();
  return run;
}

// The largest move of the estimate between two consecutive poses, and of the truth between two frames.
void expect_no_jump(const LiveRun& run) {
  double largest_truth = 0, largest_estimate = 0;
  const PoseRecord* previous = nullptr;
  for (const PoseRecord& r : run.records) {
    if (r.camera_lost) return;  // the odometry-only part is checked on its own
    if (previous != nullptr) {
      largest_estimate = std::max(
          largest_estimate, (r.vehicle_pose.translation() - previous->vehicle_pose.translation()).norm());
      largest_truth = std::max(
          largest_truth,
          (run.relative_truth(r).translation() - run.relative_truth(*previous).translation()).norm());
    }
    previous = &r;
  }
  EXPECT_LT(largest_estimate, 1.5 * largest_truth + 0.05) << "the pose jumped";
}

void expect_follows_truth(const LiveRun& run, double share) {
  const PoseRecord& last = run.records.back();
  ASSERT_FALSE(last.camera_lost);
  const Eigen::Vector3d truth = run.relative_truth(last).translation();
  EXPECT_LT((last.vehicle_pose.translation() - truth).norm(), share * truth.norm() + 0.05)
      << "estimate " << last.vehicle_pose.translation().transpose() << ", truth " << truth.transpose();
}

TEST(RavonVoFaults, BothCamerasGoneForTenSecondsTheOdometryCarriesThePoseAndTheVoResumes) {
  testing::Faults faults;
  faults.camera_gap_from_ns = 2 * kSecond;
  faults.camera_gap_to_ns = 12 * kSecond;
  faults.end_ns = 15 * kSecond;
  const LiveRun run = run_live(faults);
  ASSERT_GT(run.records.size(), 60u);
  std::size_t lost = 0, lost_with_odometry = 0, after = 0, after_ok = 0;
  const PoseRecord* before_gap = nullptr;
  const PoseRecord* first_after = nullptr;
  for (const PoseRecord& r : run.records) {
    if (r.camera_lost) {
      ++lost;
      if (!r.odometry.vision_only()) ++lost_with_odometry;
      continue;
    }
    if (lost == 0) before_gap = &r;
    if (lost > 0 && first_after == nullptr) {
      first_after = &r;
      EXPECT_TRUE(r.vo_restarted) << "10 s are too long to track across";
      EXPECT_FALSE(r.tracked_across_gap);
      continue;
    }
    if (first_after != nullptr) {
      ++after;
      if (r.vo_ok) ++after_ok;
    }
  }
  // One placeholder per 200 ms receive timeout over the 10 s gap.
  EXPECT_GE(lost, 40u);
  EXPECT_LE(lost, 52u);
  EXPECT_EQ(run.summary.camera_lost, lost);
  EXPECT_GE(lost_with_odometry, lost * 9 / 10) << "the odometry keeps the pose going";
  ASSERT_NE(before_gap, nullptr);
  ASSERT_NE(first_after, nullptr);
  EXPECT_LT(run.true_of(*before_gap), faults.camera_gap_from_ns);
  EXPECT_GE(run.true_of(*first_after), faults.camera_gap_to_ns);
  // Across the gap the pose moved as the vehicle did.
  const Eigen::Vector3d moved =
      first_after->vehicle_pose.translation() - before_gap->vehicle_pose.translation();
  const Eigen::Vector3d truly =
      run.relative_truth(*first_after).translation() - run.relative_truth(*before_gap).translation();
  EXPECT_GT(truly.norm(), 2.0);
  EXPECT_LT((moved - truly).norm(), 0.05 * truly.norm() + 0.1);
  EXPECT_GE(after_ok, after * 9 / 10) << "the VO resumed";
  expect_follows_truth(run, 0.05);
}

// One pair lost on the wire, and its successor a few ms late: a gap of two frame periods and a little. At
// the rig's timeout that is no camera gap; the VO tracks across it and no pair is dropped.
TEST(RavonVoFaults, OneLostPairWithALateSuccessorIsNoCameraGap) {
  testing::Faults faults;
  faults.camera_gap_from_ns = 1'950'000'000;  // the pair at 2.0 s
  faults.camera_gap_to_ns = 2'050'000'000;
  faults.camera_stall_from_ns = 2'050'000'000;  // the pair at 2.1 s comes 8 ms late
  faults.camera_stall_to_ns = 2'108'000'000;
  faults.end_ns = 4 * kSecond;
  const LiveRun run = run_live(faults, nullptr, camera_gap_timeout(10.0));
  ASSERT_GT(run.records.size(), 30u);
  EXPECT_EQ(run.summary.camera_lost, 0u);
  EXPECT_EQ(run.summary.out_of_order, 0u);
  EXPECT_EQ(run.records.size(), run.true_ns.size()) << "every delivered pair has its pose";
  expect_follows_truth(run, 0.05);
}

// A lost frame or two with the odometry silent as well (the bench without a DSP): the VO tracks from the
// last frame before the gap, so the motion over the gap is measured, not lost.
TEST(RavonVoFaults, AShortCameraGapIsTrackedAcrossByTheVoAlone) {
  testing::Faults faults;
  faults.odometry_gap_from_ns = 1 * kSecond;
  faults.odometry_gap_to_ns = 4 * kSecond;
  faults.camera_gap_from_ns = 2 * kSecond;
  faults.camera_gap_to_ns = 2 * kSecond + 350'000'000;
  faults.end_ns = 5 * kSecond;
  const LiveRun run = run_live(faults);
  const PoseRecord* before_gap = nullptr;
  const PoseRecord* first_after = nullptr;
  std::size_t lost = 0;
  for (const PoseRecord& r : run.records) {
    if (r.camera_lost) {
      ++lost;
      EXPECT_TRUE(r.odometry.vision_only()) << "the odometry was to be silent over the camera gap";
    } else if (lost == 0) {
      before_gap = &r;
    } else if (first_after == nullptr) {
      first_after = &r;
    }
  }
  ASSERT_GE(lost, 1u);
  ASSERT_NE(before_gap, nullptr);
  ASSERT_NE(first_after, nullptr);
  EXPECT_TRUE(first_after->tracked_across_gap);
  EXPECT_TRUE(first_after->vo_ok);
  EXPECT_FALSE(first_after->vo_restarted);
  EXPECT_TRUE(first_after->odometry.vision_only());
  // The motion over the gap in the vehicle's frame before it, so that the heading error gathered up to
  // the gap does not count against the step.
  const Eigen::Vector3d moved =
      (before_gap->vehicle_pose.inverse() * first_after->vehicle_pose).translation();
  const Eigen::Vector3d truly =
      (run.relative_truth(*before_gap).inverse() * run.relative_truth(*first_after)).translation();
  EXPECT_GT(truly.norm(), 0.3) << "the gap is to span some motion";
  EXPECT_LT((moved - truly).norm(), 0.05 * truly.norm() + 0.02)
      << "moved " << moved.transpose() << ", truly " << truly.transpose();
  expect_follows_truth(run, 0.05);
}

// Column `index` of each line after the first `skip`, as a number.
std::vector<long double> column(const std::filesystem::path& file, char separator, std::size_t index,
                                int skip) {
  std::ifstream in(file);
  std::vector<long double> values;
  std::string line;
  for (int i = 0; std::getline(in, line); ++i) {
    if (i < skip || line.empty() || line[0] == '#') continue;
    std::stringstream fields(line);
    std::string field;
    for (std::size_t k = 0; k <= index; ++k) std::getline(fields, field, separator);
    values.push_back(std::stold(field));
  }
  return values;
}

// A link that stalls for 500 ms and then delivers the pairs of the stall at once: meanwhile the driver has
// sent camera-lost placeholders, stamped at their receive timeouts, later than the first late pairs'
// exposures. Those pairs are dropped and counted; every stamp written goes forward (issue 21: trajectory.tum
// and wheels.tum went back 4.3 ms after a placeholder).
TEST(RavonVoFaults, PairsOlderThanACameraLostPoseAreDroppedAndCountedNeverWrittenOutOfOrder) {
  testing::Faults faults;
  faults.camera_stall_from_ns = 2 * kSecond + 50'000'000;
  faults.camera_stall_to_ns = 2 * kSecond + 550'000'000;
  faults.end_ns = 4 * kSecond;
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("ravon_vo_stall_" + std::to_string(getpid()));
  OutputOptions output_options;
  output_options.folder = folder;
  output_options.odometry = true;
  auto outputs = Outputs::open(output_options, Eigen::Isometry3d::Identity());
  ASSERT_TRUE(outputs) << outputs.error().message;
  const LiveRun run = run_live(faults, outputs->get());
  ASSERT_TRUE((*outputs)->finish(run.summary));

  std::size_t lost = 0;
  for (std::size_t i = 0; i < run.records.size(); ++i) {
    if (run.records[i].camera_lost) ++lost;
    if (i > 0) {
      EXPECT_GT(run.records[i].t_ns, run.records[i - 1].t_ns) << "pose " << i << " went back";
    }
  }
  ASSERT_GE(lost, 1u) << "the stall is to outlast a receive timeout";
  EXPECT_GE(run.summary.out_of_order, 1u) << "the pairs exposed before the placeholder";
  std::uint64_t queue_drops = 0;
  for (const QueueReport& q : run.summary.queues) queue_drops += q.statistics.dropped;
  EXPECT_EQ(run.records.size() + run.summary.out_of_order + queue_drops, run.true_ns.size() + lost)
      << "every delivered pair is a pose or counted";
  for (const auto& [file, separator, index, skip] :
       {std::tuple{"trajectory.tum", ' ', 0u, 0}, std::tuple{"wheels.tum", ' ', 0u, 0},
        std::tuple{"frames.csv", ',', 1u, 1}}) {
    const std::vector<long double> stamps = column(folder / file, separator, index, skip);
    ASSERT_GT(stamps.size(), 20u) << file;
    for (std::size_t i = 1; i < stamps.size(); ++i) {
      EXPECT_GT(stamps[i], stamps[i - 1]) << file << " line " << i << " went back";
    }
  }
  std::filesystem::remove_all(folder);
}

TEST(RavonVoFaults, OdometrySilentForTwoSecondsTheFramesGoVisionOnlyFlagged) {
  testing::Faults faults;
  faults.odometry_gap_from_ns = 3 * kSecond;
  faults.odometry_gap_to_ns = 5 * kSecond;
  faults.end_ns = 8 * kSecond;
  const LiveRun run = run_live(faults);
  ASSERT_GT(run.records.size(), 50u);
  std::size_t inside = 0, inside_flagged = 0, outside = 0, outside_with_prior = 0, vo_failures = 0;
  for (std::size_t i = 1; i < run.records.size(); ++i) {
    const PoseRecord& r = run.records[i];
    ASSERT_FALSE(r.camera_lost);
    if (!r.vo_ok) ++vo_failures;
    const std::int64_t t = run.true_of(r);
    if (t >= faults.odometry_gap_from_ns + 50'000'000 && t < faults.odometry_gap_to_ns) {
      ++inside;
      if (r.odometry.vision_only()) ++inside_flagged;
    } else if (t < faults.odometry_gap_from_ns - 100'000'000 || t > faults.odometry_gap_to_ns + 300'000'000) {
      ++outside;
      if (!r.odometry.vision_only()) ++outside_with_prior;
    }
  }
  EXPECT_GE(inside, 15u);
  EXPECT_EQ(inside_flagged, inside) << "every frame of the silence is vision-only and says so";
  EXPECT_GE(outside_with_prior, outside * 9 / 10) << "the prior is back after the silence";
  EXPECT_GE(run.summary.vision_only, inside);
  EXPECT_EQ(vo_failures, 0u);
  expect_no_jump(run);
  expect_follows_truth(run, 0.03);
}

class ClockStep : public ::testing::TestWithParam<std::int64_t> {};

TEST_P(ClockStep, IsDetectedReanchoredAndThePoseDoesNotJump) {
  testing::Faults faults;
  faults.clock_step_at_ns = 3 * kSecond + 50'000'000;  // between two frames
  faults.clock_step_ns = GetParam();
  faults.end_ns = 7 * kSecond;
  const LiveRun run = run_live(faults);
  ASSERT_GT(run.records.size(), 40u);
  const auto step =
      std::find_if(run.records.begin(), run.records.end(), [](const PoseRecord& r) { return r.clock_step; });
  ASSERT_NE(step, run.records.end()) << "the camera clock mapper did not re-anchor";
  ASSERT_NE(step, run.records.begin());
  EXPECT_GE(run.true_of(*step), faults.clock_step_at_ns);
  // The first frame processed after the step carries it (a slow vo stage may have dropped those between).
  EXPECT_LT(run.true_of(*(step - 1)), faults.clock_step_at_ns) << "re-anchored late";
  EXPECT_TRUE(step->odometry.vision_only()) << "no odometry delta across the step";
  EXPECT_GT(step->clock_epoch, run.records.front().clock_epoch);
  // The mapped times follow the stepped clock from the step on.
  const auto before = step - 1;
  const double mapped_gap_s = static_cast<double>(step->t_ns - before->t_ns) * 1e-9;
  const double true_gap_s = static_cast<double>(run.true_of(*step) - run.true_of(*before)) * 1e-9;
  EXPECT_NEAR(mapped_gap_s - true_gap_s, static_cast<double>(GetParam()) * 1e-9, 0.02);
  EXPECT_EQ(run.summary.clock_steps, 1u);
  std::size_t late = 0, late_with_prior = 0;
  for (const PoseRecord& r : run.records) {
    EXPECT_TRUE(r.vo_ok || &r == &run.records.front());
    // Stepped back, the frames map into times that the history already holds for earlier poses.
    const bool stamps_repeat = GetParam() < 0 && run.true_of(r) < faults.clock_step_at_ns - GetParam() &&
                               run.true_of(r) >= run.true_of(*step);
    if (stamps_repeat) {
      EXPECT_TRUE(r.odometry.vision_only()) << "a prior from the history's past";
    }
    if (run.true_of(r) > faults.clock_step_at_ns + 2 * kSecond) {
      ++late;
      if (!r.odometry.vision_only()) ++late_with_prior;
    }
  }
  std::printf("clock step %+lld ms: %zu of %zu frames from 2 s after it have an odometry prior\n",
              static_cast<long long>(GetParam() / 1'000'000), late_with_prior, late);
  if (GetParam() > 0) {
    EXPECT_GE(late_with_prior, late * 9 / 10) << "the prior is back after the step";
  }
  expect_no_jump(run);
  expect_follows_truth(run, 0.03);
}

INSTANTIATE_TEST_SUITE_P(PlusMinusOneSecond, ClockStep, ::testing::Values(kSecond, -kSecond));

}  // namespace
}  // namespace ravon::apps
