// Distributed operation (issue 6): ravon-odom-node in a child process publishes the simulated world's wheel
// odometry over loopback DDS; this process runs the same VO (StereoOdometry with the odometry gate, as
// ravon-sweep does) on the same world's frames twice in lockstep, once with the odometry fed in process
// (the simulated DSP through odometry_input's CAN source) and once with the odometry received over DDS, each
// into its own history. The two trajectories must agree. Then the node is killed and restarted later in
// the drive: the gap is flagged and no prior is built across it, and priors resume after it.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "drivers/dds/host_clock.hpp"
#include "loopback.hpp"
#include "mocks/can/sim_wheel_geometry.hpp"
#include "mocks/sim/world.hpp"
#include "odometry_input/odometry_feed.hpp"
#include "odometry_input/prior_builder.hpp"
#include "odometry_input/rig_source.hpp"
#include "test_keystore.hpp"
#include "vo/odometry_gate.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::odometry_input {
namespace {

using namespace std::chrono_literals;
using dds_testing::ChildProcess;

constexpr double kPlaybackSpeed = 2;  // the node plays the ~15 s drive in ~8 s
// The remote trajectory may differ from the local one only by what DDS changes: nav_msgs/Odometry has no
// path length, so the subscriber sums the pose steps, and the delta's covariance (from the distance) differs
// slightly, and samples lost on the way (a keep-last history that overflowed) are interpolated across; a
// track near the gate's boundary may then be classed otherwise. 1 cm over the ~20 m drive.
constexpr double kTrajectoryToleranceM = 0.01;

mocks::sim::SimConfig world_config() {
  mocks::sim::SimConfig config;  // track20, seed 1: what ravon-odom-node --source sim plays by default
  return config;
}

std::vector<std::string> node_command(const std::string& topic, double start_s) {
  return {RAVON_ODOM_NODE,
          "--source",
          "sim",
          "--scenario",
          "track20",
          "--seed",
          "1",
          "--sim-speed",
          std::to_string(kPlaybackSpeed),
          "--sim-start",
          std::to_string(start_s),
          "--topic",
          topic,
          "--wait-for-subscriber",
          "20"};
}

hal::SystemTime frame_time(const mocks::sim::SimWorld& world, std::size_t i) {
  return hal::SystemTime{world.config().camera_clock.host_epoch_ns + world.frame_true_ns(i)};
}

// Best-effort keep-last: a subscriber thread that the loaded machine stalls loses samples without DDS
// counting them. The history interpolates across holes up to the gap detector's stamp-jump limit, so that
// both call the same holes gaps.
constexpr std::int64_t kStampJumpLimitNs = 500'000'000;

FeedConfig feed_config(std::size_t samples) {
  FeedConfig config;
  config.history.capacity = samples + 1;
  config.history.max_gap_ns = kStampJumpLimitNs;
  return config;
}

drivers::dds::OdometrySubscriberConfig subscription(const std::string& topic) {
  drivers::dds::OdometrySubscriberConfig config;
  config.topic = topic;
  // Far above what a loaded 2-core machine stalls for, so that only the kill is flagged.
  config.gaps = {1'000'000'000, kStampJumpLimitNs};
  return config;
}

double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(std::lround(p * static_cast<double>(values.size() - 1)))];
}

// Publish-to-history latency of the samples received over DDS.
class LatencyLog {
 public:
  void add(const WrittenSample& w) {
    if (!w.written) return;
    std::scoped_lock lock(mutex_);
    ms_.push_back(static_cast<double>(w.in_history.ns - w.written->ns) * 1e-6);
    stamps_.push_back(w.sample.stamps.system->ns);
  }
  void print() const {
    std::scoped_lock lock(mutex_);
    ASSERT_FALSE(ms_.empty());
    std::printf("publish-to-history latency over %zu samples: p50 %.3f ms, p99 %.3f ms, max %.3f ms\n",
                ms_.size(), percentile(ms_, 0.5), percentile(ms_, 0.99), percentile(ms_, 1.0));
    std::size_t holes = 0;
    std::int64_t widest_ns = 0;
    for (std::size_t i = 1; i < stamps_.size(); ++i) {
      const std::int64_t step = stamps_[i] - stamps_[i - 1];
      if (step > 15'000'000) ++holes;
      widest_ns = std::max(widest_ns, step);
    }
    std::printf("received stream: %zu holes (steps over 15 ms), the widest %.1f ms\n", holes,
                static_cast<double>(widest_ns) * 1e-6);
  }

 private:
  mutable std::mutex mutex_;
  std::vector<double> ms_;
  std::vector<std::int64_t> stamps_;
};

struct VoRun {
  explicit VoRun(vo::StereoOdometry odometry_in) : odometry(std::move(odometry_in)) {}
  vo::StereoOdometry odometry;
  std::unique_ptr<vo::OdometryGate> gate;
  Eigen::Isometry3d camera_pose = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> vehicle_poses;
  std::size_t priors = 0;
};

void step(VoRun& run, const hal::StereoFrame& frame, const FramePrior& prior) {
  const vo::StepResult result = run.odometry.step(frame, prior.prior ? &*prior.prior : nullptr);
  Eigen::Isometry3d delta = result.camera_delta;
  // DESIGN.md step 8: where vision fails, the odometry carries the pose.
  if (!result.ok && prior.prior) delta = prior.prior->camera_delta;
  if (prior.prior) ++run.priors;
  run.camera_pose = run.camera_pose * delta.inverse();
  const Eigen::Isometry3d& vfc = run.odometry.vehicle_from_camera();
  run.vehicle_poses.push_back(vfc * run.camera_pose * vfc.inverse());
}

// How the odometry crosses: the participant this process subscribes on, the node's extra arguments
// (its enclave), and what else runs in the domain meanwhile.
struct Crossing {
  drivers::dds::Participant participant;
  std::vector<std::string> node_arguments;
  std::function<void()> while_the_node_plays;
};

// The VO run on odometry received over DDS equals the run on the same odometry in process.
void expect_the_remote_run_equals_the_in_process_one(const std::string& topic, Crossing crossing) {
  auto world = mocks::sim::SimWorld::create(world_config());
  ASSERT_TRUE(world) << world.error().message;
  const auto& samples = (*world)->wheels().samples();
  const timesync::ClockMapperConfig clock;  // the node's default (--dsp-latency-us 0)

  auto local_source =
      sim_dsp_source(samples, mocks::can::wheel_geometry_of((*world)->config().wheels), clock);
  ASSERT_TRUE(local_source) << local_source.error().message;
  auto local = OdometryFeed::start(std::move(*local_source), feed_config(samples.size()));
  ASSERT_TRUE(local) << local.error().message;

  LatencyLog latency;
  FeedConfig remote_config = feed_config(samples.size());
  remote_config.observer = [&latency](const WrittenSample& w) { latency.add(w); };
  auto remote = OdometryFeed::subscribe(crossing.participant, subscription(topic), remote_config);
  ASSERT_TRUE(remote) << remote.error().message;
  std::vector<std::string> command = node_command(topic, 0);
  command.insert(command.end(), crossing.node_arguments.begin(), crossing.node_arguments.end());
  ChildProcess node(command);
  ASSERT_TRUE(node.running());
  if (crossing.while_the_node_plays) crossing.while_the_node_plays();

  // Both histories hold the whole drive before the VO starts, so that only the odometry's origin differs.
  // (wait_for returns at the end of the in-process feed's finite source.)
  (*local)->wait_for(hal::SystemTime{std::numeric_limits<std::int64_t>::max()}, 30s);
  ASSERT_TRUE((*local)->statistics().finished) << "the in-process feed did not play the drive";
  const auto last_sample = (*local)->history().newest();
  ASSERT_TRUE(last_sample && last_sample->stamps.system);
  ASSERT_TRUE((*remote)->wait_for(*last_sample->stamps.system, 60s))
      << "received " << (*remote)->statistics().samples << " samples over DDS";
  EXPECT_EQ(node.stop(), 0);
  const FeedStatistics local_stats = (*local)->statistics();
  const FeedStatistics remote_stats = (*remote)->statistics();
  std::printf(
      "in process: %llu samples, %llu refused; over DDS: %llu samples, %llu refused, %llu lost, %llu gaps\n",
      static_cast<unsigned long long>(local_stats.samples),
      static_cast<unsigned long long>(local_stats.rejected),
      static_cast<unsigned long long>(remote_stats.samples),
      static_cast<unsigned long long>(remote_stats.rejected),
      static_cast<unsigned long long>(remote_stats.lost_samples),
      static_cast<unsigned long long>(remote_stats.gaps));
  latency.print();
  EXPECT_GT(local_stats.samples, samples.size() * 9 / 10);
  EXPECT_GT(remote_stats.samples, local_stats.samples * 9 / 10) << "samples lost on loopback";
  EXPECT_LE(remote_stats.samples, local_stats.samples) << "samples that the node did not send";

  auto make_run = [&]() {
    auto odometry = vo::StereoOdometry::create((*world)->calibration());
    EXPECT_TRUE(odometry) << odometry.error().message;
    auto run = std::make_unique<VoRun>(std::move(*odometry));
    run->gate =
        std::make_unique<vo::OdometryGate>(vo::GateParams{}, vo::OdometryParams{}, run->odometry.geometry());
    run->odometry.set_track_filter(run->gate.get());
    return run;
  };
  auto in_process = make_run();
  auto over_dds = make_run();
  const PriorBuilder local_priors(local->get(), in_process->odometry.vehicle_from_camera());
  const PriorBuilder remote_priors(remote->get(), over_dds->odometry.vehicle_from_camera());
  double max_prior_difference_m = 0;
  std::size_t different_reasons = 0;
  for (std::size_t i = 0;; ++i) {
    auto frame = (*world)->next_frame();
    if (!frame) {
      ASSERT_EQ(frame.error().code, hal::ErrorCode::kEndOfStream) << frame.error().message;
      break;
    }
    std::optional<hal::SystemTime> previous;
    if (i > 0) previous = frame_time(**world, i - 1);
    const FramePrior a = local_priors.build(previous, frame_time(**world, i));
    const FramePrior b = remote_priors.build(previous, frame_time(**world, i));
    if (a.reason != b.reason) {
      ++different_reasons;
      std::printf("frame %zu: %s in process, %s over DDS\n", i, to_string(a.reason), to_string(b.reason));
    } else if (a.vision_only() && i > 0) {
      std::printf("frame %zu: no prior (%s)\n", i, to_string(a.reason));
    }
    if (a.delta && b.delta) {
      max_prior_difference_m =
          std::max({max_prior_difference_m, std::abs(a.delta->forward_m - b.delta->forward_m),
                    std::abs(a.delta->left_m - b.delta->left_m)});
    }
    step(*in_process, frame->stereo, a);
    step(*over_dds, frame->stereo, b);
  }
  ASSERT_EQ(in_process->vehicle_poses.size(), (*world)->frame_count());
  // Frame 0 is a little before the first odometry sample and the last one after the last: no prior for
  // frame 1 and the last frame; all others have one.
  EXPECT_GE(in_process->priors, (*world)->frame_count() - 3);
  // Only a stall of the subscriber longer than the stamp-jump limit would make a frame vision-only here.
  EXPECT_LE(different_reasons, 2u);
  double max_difference_m = 0;
  for (std::size_t i = 0; i < in_process->vehicle_poses.size(); ++i) {
    max_difference_m = std::max(
        max_difference_m,
        (in_process->vehicle_poses[i].translation() - over_dds->vehicle_poses[i].translation()).norm());
  }
  const double path_m = in_process->vehicle_poses.back().translation().norm();
  std::printf(
      "%zu frames: remote vs in-process priors differ by at most %.3g m per frame, trajectories by at "
      "most %.3g m (end %.2f m from the start)\n",
      in_process->vehicle_poses.size(), max_prior_difference_m, max_difference_m, path_m);
  // Equal but for the interpolation across the samples lost on the way (a few mm on the curves).
  EXPECT_LT(max_prior_difference_m, 0.02);
  EXPECT_LT(max_difference_m, kTrajectoryToleranceM);
  EXPECT_GT(path_m, 5.0) << "the VO did not move";
}

TEST(RemoteOdometry, VoWithOdometryFromAnotherProcessEqualsTheInProcessRun) {
  dds_testing::use_loopback_config();
  auto participant = drivers::dds::Participant::create();
  ASSERT_TRUE(participant) << participant.error().message;
  expect_the_remote_run_equals_the_in_process_one(dds_testing::private_topic("/wheel/odom"),
                                                  {std::move(*participant), {}, {}});
}

TEST(RemoteOdometry, AKilledAndRestartedNodeIsAFlaggedGapThatNoPriorCrosses) {
  dds_testing::use_loopback_config();
  auto world = mocks::sim::SimWorld::create(world_config());  // for its frame times; nothing is rendered
  ASSERT_TRUE(world) << world.error().message;
  const auto& samples = (*world)->wheels().samples();
  const std::int64_t epoch = (*world)->config().camera_clock.host_epoch_ns;
  auto local_source = sim_dsp_source(samples, mocks::can::wheel_geometry_of((*world)->config().wheels), {});
  ASSERT_TRUE(local_source) << local_source.error().message;
  auto local = OdometryFeed::start(std::move(*local_source), feed_config(samples.size()));
  ASSERT_TRUE(local) << local.error().message;

  auto participant = drivers::dds::Participant::create();
  ASSERT_TRUE(participant) << participant.error().message;
  FeedConfig config = feed_config(samples.size());
  config.silent_after_ns = 500'000'000;
  config.gap_flag_hold_ns = 30'000'000'000;  // longer than the test, so the flag cannot expire in it
  const std::string topic = dds_testing::private_topic("/wheel/odom");
  auto remote = OdometryFeed::subscribe(*participant, subscription(topic), config);
  ASSERT_TRUE(remote) << remote.error().message;
  const auto now = [] { return drivers::dds::host_now(); };

  constexpr std::int64_t kKillAfterNs = 5'000'000'000;
  constexpr double kRestartAtS = 8;
  constexpr std::int64_t kCheckUntilNs = 12'000'000'000;
  auto node = std::make_unique<ChildProcess>(node_command(topic, 0));
  ASSERT_TRUE((*remote)->wait_for(hal::SystemTime{epoch + kKillAfterNs}, 60s));
  EXPECT_EQ((*remote)->health(now()).state, FeedState::kOk);
  node->kill_hard();  // a crash: no goodbye, only silence
  bool silent = false;
  for (int i = 0; i < 200 && !silent; ++i) {
    std::this_thread::sleep_for(50ms);
    silent = (*remote)->health(now()).state == FeedState::kSilent;
  }
  ASSERT_TRUE(silent) << "the silence after the kill was not flagged";

  node = std::make_unique<ChildProcess>(node_command(topic, kRestartAtS));
  ASSERT_TRUE((*remote)->wait_for(hal::SystemTime{epoch + kCheckUntilNs}, 60s))
      << "nothing after the restart";
  const FeedHealth health = (*remote)->health(now());
  EXPECT_EQ(health.state, FeedState::kGap) << to_string(health.state);
  ASSERT_TRUE(health.last_gap && health.last_gap->first_after);
  const FeedGap gap = *health.last_gap;
  std::printf("gap flagged: %s, from %.3f s to %.3f s of the drive\n", gap.cause,
              static_cast<double>(gap.last_before.ns - epoch) * 1e-9,
              static_cast<double>(gap.first_after->ns - epoch) * 1e-9);
  EXPECT_STREQ(gap.cause, "writer changed");
  EXPECT_GE(gap.last_before.ns, epoch + kKillAfterNs);
  EXPECT_LT(gap.last_before.ns, epoch + static_cast<std::int64_t>(kRestartAtS * 1e9));
  EXPECT_GE(gap.first_after->ns, epoch + static_cast<std::int64_t>(kRestartAtS * 1e9));
  EXPECT_EQ((*remote)->statistics().gaps, 1u);
  EXPECT_EQ(node->stop(), 0);

  // Frame by frame: priors before the gap and after it equal the in-process ones; none across or inside it.
  (*local)->wait_for(hal::SystemTime{std::numeric_limits<std::int64_t>::max()}, 30s);
  const Eigen::Isometry3d vehicle_from_camera = (*world)->vehicle_from_left();
  const PriorBuilder local_priors(local->get(), vehicle_from_camera);
  const PriorBuilder remote_priors(remote->get(), vehicle_from_camera);
  std::size_t before = 0, across = 0, after = 0;
  double max_difference_m = 0;
  for (std::size_t i = 2; i < (*world)->frame_count() && frame_time(**world, i).ns <= epoch + kCheckUntilNs;
       ++i) {
    const hal::SystemTime from = frame_time(**world, i - 1);
    const hal::SystemTime to = frame_time(**world, i);
    const FramePrior a = local_priors.build(from, to);
    const FramePrior b = remote_priors.build(from, to);
    ASSERT_EQ(a.reason, NoPrior::kNone) << "frame " << i << ": " << to_string(a.reason);
    if (to.ns <= gap.last_before.ns || from.ns >= gap.first_after->ns) {
      ASSERT_EQ(b.reason, NoPrior::kNone) << "frame " << i << ": " << to_string(b.reason);
      max_difference_m = std::max({max_difference_m, std::abs(a.delta->forward_m - b.delta->forward_m),
                                   std::abs(a.delta->left_m - b.delta->left_m)});
      (to.ns <= gap.last_before.ns ? before : after)++;
    } else {
      EXPECT_EQ(b.reason, NoPrior::kGap) << "frame " << i << ": " << to_string(b.reason);
      EXPECT_TRUE(b.vision_only());
      ++across;
    }
  }
  std::printf(
      "frames with a prior before the gap %zu, vision-only across it %zu, with a prior after it %zu; "
      "priors differ from the in-process ones by at most %.3g m\n",
      before, across, after, max_difference_m);
  // Frames 2..120: the kill lands a little after 5 s of the drive (later on a loaded machine), the restart
  // at 8 s.
  EXPECT_GE(before, 45u);
  EXPECT_GE(across, 15u);
  EXPECT_GE(after, 35u);
  // As in the lockstep test: equal but for the interpolation across samples lost on the way, and the
  // restarted node maps the DSP clock afresh (1 ms of mapping error moves a 10 Hz delta by ~1.3 mm).
  EXPECT_LT(max_difference_m, 0.02);
}

// Issue 24: the node and this process as enclaves of one keystore, while an unsecured ravon-odom-node in
// the same domain publishes a fake drive on the same topic at 100 Hz. Last in this file: once a process
// has a secured participant, Cyclone refuses it an unsecured one (ctest runs each test on its own).
TEST(RemoteOdometry, SecuredTheRunIsTheSameAndAnUnsecuredInjectorChangesNothing) {
  dds_testing::use_loopback_config();
  const std::string topic = dds_testing::private_topic("/wheel/odom");
  dds_testing::TestKeystore keys;
  ASSERT_TRUE(keys.created()) << keys.created().error().message;
  ASSERT_TRUE(keys.add("/ravon/odom_node", {{topic, std::string(drivers::dds::kTimeHealthTopic)}, {}}));
  ASSERT_TRUE(keys.add("/ravon/vo", {{}, {topic}}));
  auto participant = drivers::dds::keystore::create_participant(keys.settings("/ravon/vo"));
  ASSERT_TRUE(participant) << participant.error().message;

  const std::vector<std::string> fake_drive{RAVON_ODOM_NODE, "--topic", topic,     "--rate", "100",
                                            "--drive",       "circle",  "--speed", "3"};
  std::unique_ptr<ChildProcess> injector;
  std::optional<int> blind_exit;
  const auto inject = [&] {
    injector = std::make_unique<ChildProcess>(fake_drive);
    // The same node told to wait for a subscriber finds none: it sees no secured reader of the topic.
    std::vector<std::string> waiting = fake_drive;
    waiting.insert(waiting.end(), {"--wait-for-subscriber", "3"});
    blind_exit = ChildProcess(waiting).wait(20s);
  };
  expect_the_remote_run_equals_the_in_process_one(
      topic, {std::move(*participant),
              {"--keystore", keys.root().string(), "--enclave", "/ravon/odom_node"},
              inject});
  ASSERT_TRUE(injector && injector->running());
  EXPECT_EQ(injector->stop(), 0) << "the injector did not run through";
  EXPECT_EQ(blind_exit, 1) << "the unsecured node saw a subscriber";
}

}  // namespace
}  // namespace ravon::odometry_input
