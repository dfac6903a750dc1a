// The hardware-in-the-loop loop on the fake bench: ravon-fake-stereo serves the simulated world as two
// GigE Vision cameras on loopback, the simulated DSP's frames come on a mock bus, the recorder records
// both while the VO runs live on every pair received; then the recording is replayed through the mocks
// into the VO and the wheel odometry. The replayed poses must match the live ones.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "../aravis/child_process.hpp"
#include "drivers/aravis/stereo_camera.hpp"
#include "fake_stereo/loopback_address.hpp"
#include "mocks/can/sim_wheel_geometry.hpp"
#include "mocks/dataset/stereo_dataset.hpp"
#include "mocks/recording/recording_csv.hpp"
#include "mocks/recording/recording_reader.hpp"
#include "mocks/sim/world.hpp"
#include "record/capture.hpp"
#include "record/recorder.hpp"
#include "record_fixtures.hpp"
#include "replay/pipeline_replay.hpp"
#include "vo/stereo_odometry.hpp"

namespace ravon::record::testing {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr const char* kLeftAddress = "127.0.21.1";
constexpr const char* kRightAddress = "127.0.21.2";
constexpr std::size_t kServedFrames = 16;
constexpr std::size_t kRecordedPairs = 12;
// The images go through lossless PNG, so the replay sees the live bytes: the poses agree to rounding.
constexpr double kPoseTolerance = 1e-9;  // m and rad

struct LivePose {
  std::int64_t t_ns = 0;
  std::uint64_t device_ticks = 0;
  bool ok = false;
  Eigen::Isometry3d pose;
};

double rotation_difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
}

TEST(FakeBench, RecordsLosslesslyAndTheReplayedPosesMatchTheLiveRun) {
  for (const char* address : {kLeftAddress, kRightAddress}) {
    if (auto status = fake_stereo::ensure_local_address(address); !status)
      GTEST_SKIP() << "no loopback address for the fake cameras: " << status.error().message;
  }
  mocks::sim::SimConfig sim;  // what ravon-fake-stereo --source sim renders: track20, seed 1
  sim.seed = 1;
  sim.scenario = mocks::sim::Scenario::kTrack20;
  auto world = mocks::sim::SimWorld::create(sim);
  ASSERT_TRUE(world) << world.error().message;

  aravis::testing::ChildProcess server = aravis::testing::ChildProcess::start(
      {RAVON_FAKE_STEREO, "--left-address", kLeftAddress, "--right-address", kRightAddress, "--left-serial",
       "RECORD-L", "--right-serial", "RECORD-R", "--source", "sim", "--max-frames",
       std::to_string(kServedFrames)},
      "ready", 180s);
  ASSERT_TRUE(server.running()) << server.output();

  aravis::StereoRigConfig cameras;
  cameras.left.id = "RECORD-L";
  cameras.right.id = "RECORD-R";
  cameras.transport = aravis::TransportConfig::loopback();
  cameras.transport.frame_timeout = 1500ms;
  auto camera = aravis::AravisStereoCamera::open(cameras);
  ASSERT_TRUE(camera) << camera.error().message;

  RecordSources sources;
  sources.camera = std::move(*camera);
  sources.can = dsp_bus((*world)->wheels().samples());
  sources.calibration = (*world)->calibration();
  sources.wheels = mocks::can::wheel_geometry_of(sim.wheels);

  TempFolder temp;
  const fs::path root = temp.path() / "bench";
  RecorderOptions options;
  options.wheels = sources.wheels;
  auto recorder = Recorder::create(root, sources.calibration, options);
  ASSERT_TRUE(recorder) << recorder.error().message;

  auto live_vo = vo::StereoOdometry::create(sources.calibration);
  ASSERT_TRUE(live_vo) << live_vo.error().message;
  std::vector<LivePose> live;
  const std::atomic<bool> stop{false};
  auto capture =
      run_capture(sources, **recorder, stop, {60, kRecordedPairs}, [&](const hal::StereoFrame& pair) {
        const vo::StepResult step = live_vo->step(pair);
        live.push_back({mocks::recording::recording_time_ns(pair.left.stamps), pair.left.stamps.device.ticks,
                        step.ok, step.camera_pose});
      });
  ASSERT_TRUE(capture) << capture.error().message;
  const RecorderReport report = (*recorder)->finish();
  ASSERT_FALSE(report.failure) << report.failure->message;
  ASSERT_EQ(capture->pairs_received, kRecordedPairs);

  // Nothing lost: every pair and every CAN frame offered is on disk, and the DSP's samples came through.
  EXPECT_EQ(report.pairs.offered, kRecordedPairs);
  EXPECT_EQ(report.pairs.written, kRecordedPairs);
  EXPECT_EQ(report.pairs.dropped, 0u);
  const std::size_t samples = (*world)->wheels().samples().size();
  EXPECT_EQ(report.can_frames.offered, 3 * samples);
  EXPECT_EQ(report.can_frames.written, 3 * samples);
  EXPECT_EQ(report.can_frames.dropped, 0u);
  EXPECT_EQ(report.dsp_rejected, 0u);
  EXPECT_EQ(report.wheel_samples, samples);
  EXPECT_EQ(report.odometry_rows, samples);

  auto reader = mocks::recording::RecordingReader::open(root);
  ASSERT_TRUE(reader) << reader.error().message;
  auto stereo = reader->stereo();
  ASSERT_TRUE(stereo) << stereo.error().message;
  ASSERT_EQ(stereo->pairs.size(), kRecordedPairs);
  for (std::size_t i = 0; i < kRecordedPairs; ++i) {
    EXPECT_EQ(stereo->pairs[i].left_stamps.device.ticks, live[i].device_ticks) << "pair " << i;
    EXPECT_EQ(stereo->pairs[i].left_stamps.host_arrival.ns, live[i].t_ns) << "pair " << i;
  }
  auto wheel_samples = reader->wheel_samples();
  ASSERT_TRUE(wheel_samples) << wheel_samples.error().message;
  EXPECT_EQ(wheel_samples->size(), samples);
  EXPECT_TRUE(fs::is_regular_file(root / "odometry0" / "data.csv"));
  // What ravon-vo --asl reads.
  auto asl = mocks::dataset::load_stereo_dataset(root);
  ASSERT_TRUE(asl) << asl.error().message;
  EXPECT_EQ(asl->pairs.size(), kRecordedPairs);

  replay::PipelineOptions replay_options;
  replay_options.wheels = sources.wheels;
  auto replayed = replay::replay_pipeline(root, replay_options);
  ASSERT_TRUE(replayed) << replayed.error().message;
  ASSERT_EQ(replayed->poses.size(), live.size());
  EXPECT_EQ(replayed->read_errors, 0u);
  EXPECT_EQ(replayed->can_frames, 3 * samples);
  EXPECT_EQ(replayed->wheel_samples, samples);
  EXPECT_EQ(replayed->wheel_odometry.size(), samples);
  std::size_t tracked = 0;
  double worst_m = 0;
  double worst_rad = 0;
  for (std::size_t i = 0; i < live.size(); ++i) {
    const replay::ReplayedPose& pose = replayed->poses[i];
    EXPECT_EQ(pose.t_ns, live[i].t_ns) << "pair " << i;
    EXPECT_EQ(pose.ok, live[i].ok) << "pair " << i;
    tracked += pose.ok ? 1 : 0;
    worst_m = std::max(worst_m, (pose.camera_pose.translation() - live[i].pose.translation()).norm());
    worst_rad = std::max(worst_rad, rotation_difference(pose.camera_pose, live[i].pose));
  }
  EXPECT_LE(worst_m, kPoseTolerance);
  EXPECT_LE(worst_rad, kPoseTolerance);
  // The comparison means something only if the VO tracked and moved.
  EXPECT_GE(tracked, kRecordedPairs / 2);
  double farthest_m = 0;
  for (const LivePose& pose : live) farthest_m = std::max(farthest_m, pose.pose.translation().norm());
  EXPECT_GT(farthest_m, 0.05);
  RecordProperty("worst_translation_difference_m", std::to_string(worst_m));
  RecordProperty("worst_rotation_difference_rad", std::to_string(worst_rad));
}

}  // namespace
}  // namespace ravon::record::testing
