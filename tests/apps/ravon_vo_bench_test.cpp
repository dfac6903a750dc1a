// The bench end to end: ravon-fake-stereo serving the simulated world (track20) as two GigE Vision cameras on
// loopback and its encoder DSP, in step, on an SLCAN adapter emulated on a pty; ravon-vo --config on a bench
// rig file reads them through Aravis and the SLCAN driver, live. The poses are matched to the simulated
// frames by their device stamps and scored against the world's truth; the frames must have had the
// odometry. The same with the cameras on the simulated pan/tilt unit, panning, its frames on the DSP's
// adapter: each frame must have had the head's pose, within half a degree of the unit's at its exposure. And
// a recording of that bench (ravon-record) replayed by ravon-vo --asl, scored the same way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fake_rig.hpp"
#include "mocks/sim/world.hpp"
#include "test_support/logged_child.hpp"
#include "trajectory_metrics.hpp"

namespace ravon::apps {
namespace {

using aravis::testing::FakeRigAddresses;

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, separator);) fields.push_back(field);
  return fields;
}

// The fixed cameras' extrinsics, or the simulated pan/tilt unit's chain (mocks::sim::sim_head_chain) in the
// rig's terms, with the unit's latency.
constexpr const char* kFixedCameras =
    "extrinsics:\n  vehicle_from_camera: {translation_m: [0.5, 0.15, 1.5], roll_deg: 0, pitch_deg: 5.729578, "
    "yaw_deg: 0}\n";
constexpr const char* kPanTiltHead =
    "head:\n  vehicle_from_base: {translation_m: [0.5, 0, 1.38]}\n"
    "  pan_from_tilt_joint: {translation_m: [0, 0, 0.12]}\n"
    "  tilt_from_camera: {translation_m: [0, 0.15, 0], roll_deg: 0, pitch_deg: 5.729578, yaw_deg: 0}\n";

// The bench of one test: the fake cameras serving the simulated world (its unit on `profile`), the world to
// score against, and a folder with the rig file that names them (apps/rig/examples/bench.yaml with this
// test's serials and SLCAN pty).
struct Bench {
  bool moving = false;
  std::string head_profile;
  std::optional<fake_stereo::FrameLibrary> library;
  std::unique_ptr<mocks::sim::SimWorld> world;
  std::filesystem::path dir;
  aravis::testing::ChildProcess server;
};

void start_bench(const FakeRigAddresses& rig, mocks::sim::HeadProfile profile, Bench& bench) {
  bench.moving = profile != mocks::sim::HeadProfile::kFixed;
  bench.head_profile = mocks::sim::to_string(profile);
  if (auto why = aravis::testing::loopback_unavailable(rig))
    GTEST_SKIP() << "no loopback addresses: " << *why;
  fake_stereo::SourceOptions source;
  source.kind = "sim";
  source.max_frames = 155;
  source.head_profile = profile;
  auto library = fake_stereo::load_library(source);
  ASSERT_TRUE(library) << library.error().message;
  bench.library.emplace(std::move(*library));
  mocks::sim::SimConfig config;
  config.head.profile = profile;
  auto world = mocks::sim::SimWorld::create(config);
  ASSERT_TRUE(world) << world.error().message;
  bench.world = std::move(*world);

  // One folder per test: a failed one's stays when the next test of the run starts.
  bench.dir =
      std::filesystem::temp_directory_path() /
      ("ravon_vo_bench_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
       "_" + std::to_string(getpid()));
  std::filesystem::remove_all(bench.dir);
  std::filesystem::create_directories(bench.dir);
  {
    std::ofstream yaml(bench.dir / "bench.yaml");
    yaml << "name: bench-test\nsource: {kind: gige}\ncameras:\n"
         << "  left: {id: " << rig.left_serial << ", pixel_format: Mono8, rate_hz: 10}\n"
         << "  right: {id: " << rig.right_serial << ", pixel_format: Mono8, rate_hz: 10}\n"
         << "  transport: {loopback: true, frame_timeout_ms: 1500}\n"
         << "  pairing: {clock: device, tolerance_ms: 2}\n"
         << "calibration: {format: opencv, path: " << RAVON_SOURCE_DIR
         << "/apps/rig/examples/bench_calibration.yaml}\n"
         << (bench.moving ? kPanTiltHead : kFixedCameras)
         << "can: {backend: slcan, device: " << (bench.dir / "slcan").string() << ", bitrate: 500000}\n"
         << "wheels: {mode: four_wheel, wheel_radius_m: 0.32, ticks_per_revolution: 2048, wheelbase_m: 1.6, "
            "track_m: 1.2}\n"
         << "time: {camera_latency_ms: 4.0, dsp_latency_ms: 1.5, ptu_latency_ms: 1.0, pairing_wait_ms: 50}\n";
  }
  bench.server = aravis::testing::serve(
      rig, source, "both",
      {"--fps", "10", "--dsp-pty", (bench.dir / "slcan").string(), "--head-profile", bench.head_profile});
  ASSERT_TRUE(bench.server.running()) << bench.server.output();
}

std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `arguments` with the output into `log`, which `text` then holds; the exit status.
int run_logged(const std::vector<std::string>& arguments, const std::filesystem::path& log,
               std::string& text) {
  const int status = test_support::run_logged(arguments, log);
  text = text_of(log);
  return status;
}

// Scores the poses that ravon-vo wrote to `out` against the world's truth, by their device stamps, and checks
// that the frames had the odometry (and the head's pose). `min_scored`: the stretch's least length.
void score(const Bench& bench, const std::filesystem::path& out, std::size_t min_scored) {
  const bool moving = bench.moving;
  // Each pose's simulated frame, by the left device stamp (frames.csv's last column).
  std::ifstream csv(out / "frames.csv");
  std::ifstream tum(out / "trajectory.tum");
  std::string header, row, pose_line;
  std::getline(csv, header);
  const std::vector<std::string> columns = split(header, ',');
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const std::size_t odometry_column = column("odometry"), distrusted_column = column("prior_distrusted");
  const std::size_t ticks_column = column("device_ticks"), head_column = column("head");
  const std::size_t pan_column = column("pan_deg");
  ASSERT_LT(ticks_column, columns.size());
  ASSERT_LT(odometry_column, columns.size());
  ASSERT_LT(distrusted_column, columns.size());
  EXPECT_LT(column("filter_overruled"), columns.size()) << header;
  std::vector<std::size_t> index;
  std::vector<bool> with_odometry, distrusted, with_head;
  std::vector<double> pan_deg;
  std::vector<Eigen::Isometry3d> estimate;
  std::size_t camera_lost_rows = 0;
  while (tum.peek() == '#') std::getline(tum, pose_line);  // trajectory.tum's header: its frame, its columns
  while (std::getline(csv, row) && std::getline(tum, pose_line)) {
    // A loaded machine can starve the receiver past its frame timeout: that row is the honest report of
    // it, an odometry-only pose at the time the loss was seen, and belongs to no simulated frame.
    if (row.find("\"camera lost\"") != std::string::npos) {
      ++camera_lost_rows;
      continue;
    }
    const std::vector<std::string> fields = split(row, ',');
    const auto stamp = bench.library->frame_for_stamp(std::stoull(fields.at(ticks_column)));
    ASSERT_TRUE(stamp) << "a pose whose stamp is no simulated frame: " << row;
    const std::vector<std::string> p = split(pose_line, ' ');
    ASSERT_EQ(p.size(), 8u);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(std::stod(p[1]), std::stod(p[2]), std::stod(p[3]));
    pose.linear() = Eigen::Quaterniond(std::stod(p[7]), std::stod(p[4]), std::stod(p[5]), std::stod(p[6]))
                        .normalized()
                        .toRotationMatrix();
    index.push_back(*stamp);
    estimate.push_back(pose);
    with_odometry.push_back(fields.at(odometry_column) == "\"ok\"");
    distrusted.push_back(fields.at(distrusted_column) == "1");
    with_head.push_back(fields.at(head_column) == (moving ? "\"pose\"" : "\"fixed\""));
    pan_deg.push_back(moving ? std::stod(fields.at(pan_column)) : 0.0);
  }
  // The cameras repeat the drive: score the longest stretch where the frames go forward.
  std::size_t best_from = 0, best_length = 0;
  for (std::size_t from = 0; from < index.size();) {
    std::size_t to = from + 1;
    while (to < index.size() && index[to] > index[to - 1]) ++to;
    if (to - from > best_length) best_from = from, best_length = to - from;
    from = to;
  }
  // On a moving head, not from the first two frames of a repetition either (see the pan check below): the
  // anchor's head pose orients the whole stretch.
  // Nor from a frame without the head's pose (one that came before the unit's first report).
  while (moving && best_length > 0 && (index[best_from] < 2 || !with_head[best_from]))
    ++best_from, --best_length;
  ASSERT_GE(best_length, min_scored) << "too few consecutive frames to score (" << camera_lost_rows
                                     << " rows reported the cameras lost)";
  eval::Trajectory est, truth;
  const Eigen::Isometry3d origin = estimate[best_from].inverse();
  for (std::size_t i = best_from; i < best_from + best_length; ++i) {
    est.push_back(origin * estimate[i]);
    truth.push_back(bench.world->trajectory().at(bench.world->frame_true_ns(index[i])).world_from_vehicle);
  }
  std::size_t skipped = 0, odometry_frames = 0, distrusted_frames = 0, head_frames = 0;
  for (std::size_t i = best_from + 1; i < best_from + best_length; ++i) {
    skipped += index[i] - index[i - 1] - 1;
    if (with_odometry[i]) ++odometry_frames;
    if (distrusted[i]) ++distrusted_frames;
    if (with_head[i]) ++head_frames;
  }
  // The pan each frame was placed with, against the simulated unit's at that frame's exposure.
  double worst_pan_deg = 0;
  // Not the first two frames of a repetition: the unit jumps back with the images there, and its decoder
  // refuses the jump as faster than a joint can turn until it takes a new baseline.
  for (std::size_t i = best_from; i < best_from + best_length; ++i) {
    if (index[i] < 2) continue;
    const double truth_deg =
        bench.world->head().at(bench.world->frame_true_ns(index[i])).pan_rad / mocks::sim::kRadPerDeg;
    worst_pan_deg = std::max(worst_pan_deg, std::abs(pan_deg[i] - truth_deg));
  }
  const eval::TrajectoryMetrics m = eval::evaluate(est, truth);
  std::printf(
      "bench (head %s): %zu poses scored (frames %zu..%zu, %zu lost on the way), path %.2f m, end-point "
      "drift %.3f %%, mean deviation %.4f m, ATE RMSE %.4f m; %zu with the odometry, %zu with the prior "
      "distrusted, %zu with the head's pose, its pan at most %.3f degree off the unit's at the exposure\n",
      bench.head_profile.c_str(), best_length, index[best_from], index[best_from + best_length - 1], skipped,
      m.path_length_m, m.end_drift_percent, m.mean_deviation_m, m.ate_rmse_m, odometry_frames,
      distrusted_frames, head_frames, worst_pan_deg);
  // A panning head drifts about twice as far as a fixed one (the simulator's sweep shows why), and more on a
  // loaded machine: the head's pose at the first scored frame orients the whole stretch, and 1 degree there
  // (which a busy 2-core VM has produced) is 1.8 % over 13 m. A frame out of step gives 6 %.
  EXPECT_LE(m.end_drift_percent, moving ? 2.5 : 0.5);
  // Within 50 ms at the swing's 38 degrees/s (0.11 degree on a quiet machine); a frame out of step is 3.8.
  EXPECT_LT(worst_pan_deg, 2.0);
  EXPECT_LE(m.mean_deviation_m, moving ? 0.2 : 0.05);
  // The DSP is in step with the cameras: the frames have the odometry, and it agrees with the images.
  EXPECT_GE(odometry_frames, (best_length - 1) * 9 / 10);
  EXPECT_LE(distrusted_frames, (best_length - 1) / 10);
  // The unit is in step too: each frame has the head's pose at its exposure.
  EXPECT_GE(head_frames, (best_length - 1) * 9 / 10);
}

// Keeps a failed run's folder (its log, frames.csv and trajectories: a rare failure on a loaded machine is
// seen once), else removes it.
void finish(const Bench& bench) {
  if (::testing::Test::HasFailure()) {
    std::printf("kept %s for the failure\n", bench.dir.c_str());
  } else {
    std::filesystem::remove_all(bench.dir);
  }
}

// Runs ravon-vo live on the bench and scores it.
void run_bench(const FakeRigAddresses& rig, mocks::sim::HeadProfile profile) {
  Bench bench;
  ASSERT_NO_FATAL_FAILURE(start_bench(rig, profile, bench));
  if (::testing::Test::IsSkipped()) return;
  std::string log;
  const int status =
      run_logged({RAVON_VO_BINARY, "--config", (bench.dir / "bench.yaml").string(), "--max-frames", "150",
                  "--no-display", "--output", (bench.dir / "out").string()},
                 bench.dir / "vo.log", log);
  bench.server.stop();
  ASSERT_EQ(status, 0) << log;
  const std::size_t summary = log.find("\nframes ");
  std::printf("%s", summary == std::string::npos ? log.c_str() : log.substr(summary).c_str());
  ASSERT_NO_FATAL_FAILURE(score(bench, bench.dir / "out", 60));
  EXPECT_TRUE(std::filesystem::exists(bench.dir / "out" / "top_view.png")) << "no top view of the live run";
  finish(bench);
}

TEST(RavonVoBench, FakeGigeStereoAndDspOnLoopbackMeetTheSimulatedTrackBar) {
  run_bench({"127.0.6.1", "127.0.6.2", "BENCH-L", "BENCH-R"}, mocks::sim::HeadProfile::kFixed);
}

// The same with the cameras on the unit, panning +-30 degrees at 0.2 Hz, its frames on the DSP's adapter.
TEST(RavonVoBench, APanningHeadOnTheDspsBusMeetsTheSameBar) {
  run_bench({"127.0.6.3", "127.0.6.4", "BENCH-HL", "BENCH-HR"}, mocks::sim::HeadProfile::kSinusoid);
}

// A recording of the panning bench (ravon-record on the same rig file: the pairs with their device stamps,
// every CAN frame of the shared adapter, the unit's among them, and the rig with its head) replays through
// ravon-vo --asl with the head's pose on every frame, and meets the live run's bar. The same recording with
// its rig's head taken for fixed cameras does not: the filter overrules the images on most frames.
TEST(RavonVoBench, ARecordingOfThePanningHeadReplaysWithTheHeadsPose) {
  Bench bench;
  ASSERT_NO_FATAL_FAILURE(start_bench({"127.0.6.5", "127.0.6.6", "BENCH-RL", "BENCH-RR"},
                                      mocks::sim::HeadProfile::kSinusoid, bench));
  if (::testing::Test::IsSkipped()) return;
  const std::filesystem::path recording = bench.dir / "recording";
  std::string log;
  const int recorded = run_logged({RAVON_RECORD_BINARY, "--config", (bench.dir / "bench.yaml").string(),
                                   "--max-pairs", "90", "-o", recording.string()},
                                  bench.dir / "record.log", log);
  bench.server.stop();
  ASSERT_EQ(recorded, 0) << log;

  const auto replay = [&](const std::string& name, std::string& text) {
    return run_logged({RAVON_VO_BINARY, "--asl", recording.string(), "--no-display", "--no-publish",
                       "--output", (bench.dir / name).string()},
                      bench.dir / (name + ".log"), text);
  };
  ASSERT_EQ(replay("replay", log), 0) << log;
  // How the start was stamped again and where the origin went (the recording may begin before the unit's
  // first report: ravon-record opens the cameras first).
  for (const char* line : {"frames waited for the camera clock", "before the pan/tilt unit's first report"}) {
    const std::size_t at = log.find(line);
    if (at == std::string::npos) continue;
    const std::size_t from = log.rfind('\n', at) + 1;
    std::printf("%s\n", log.substr(from, log.find('\n', at) - from).c_str());
  }
  std::printf("%s", log.substr(std::min(log.size(), log.find("\nframes "))).c_str());
  // 90 of the drive's 155 frames: where the cameras repeat it, the longer part has 45 at least.
  ASSERT_NO_FATAL_FAILURE(score(bench, bench.dir / "replay", 44));
  const auto overruled = [](const std::string& text) {
    const std::string key = "overruled by the filter ";
    const std::size_t at = text.find(key);
    return at == std::string::npos ? -1 : std::stoi(text.substr(at + key.size()));
  };
  const int with_head = overruled(log);
  ASSERT_GE(with_head, 0) << log;

  // The control: the recording's rig with the unit's chain replaced by the fixed cameras' extrinsics.
  std::string rig_text = text_of(recording / "rig.yaml");
  const std::size_t head = rig_text.find(kPanTiltHead);
  ASSERT_NE(head, std::string::npos) << "the recording's rig.yaml is not the bench's: " << rig_text;
  rig_text.replace(head, std::string(kPanTiltHead).size(), kFixedCameras);
  std::ofstream(recording / "rig.yaml") << rig_text;
  ASSERT_EQ(replay("fixed", log), 0) << log;
  const int without_head = overruled(log);
  std::printf("replayed: the filter overruled %d frames with the head, %d taking the cameras for fixed\n",
              with_head, without_head);
  EXPECT_GT(without_head, 3 * with_head + 20) << log;
  finish(bench);
}

}  // namespace
}  // namespace ravon::apps
