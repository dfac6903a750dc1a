// A ravon-record recording replays as its live run ran (issue 21, defect 4): ravon-vo --asl on it takes
// the recorded CAN odometry, the rig's extrinsics and the cameras' recorded stamps, and writes the poses the
// live run wrote, byte for byte; the recording's T_BS is the rig's vehicle_from_camera; every trajectory
// file says its frame. So does a recording of the built-in world (ravon-record --sim), which has no rig
// file to copy, and one of the world with its cameras on the panning pan/tilt unit (issue 23), whose reports
// the recording's can0 holds beside the DSP's.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mocks/recording/recording_reader.hpp"
#include "rig/rig_config.hpp"
#include "test_support/logged_child.hpp"

namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

// ravon-record and ravon-vo, 25 pairs each, on out/rig.yaml: the recording at `recording`, the live run in
// out/live.
void record_and_run_live(const fs::path& out, const fs::path& recording) {
  ASSERT_EQ(ravon::test_support::run_logged({RAVON_RECORD_BINARY, "--config", (out / "rig.yaml").string(),
                                             "--max-pairs", "25", "-o", recording.string()},
                                            out / "record.log"),
            0)
      << text_of(out / "record.log");
  ASSERT_EQ(ravon::test_support::run_logged(
                {RAVON_VO_BINARY, "--config", (out / "rig.yaml").string(), "--max-frames", "25",
                 "--no-display", "--no-publish", "--output", (out / "live").string()},
                out / "live.log"),
            0)
      << text_of(out / "live.log");
}

// ravon-vo --asl on `recording` into out/replay: every frame after the first had the recorded odometry,
// and the poses, stamps and wheel trajectory are those of the live run in out/live.
void expect_replay_as_live(const fs::path& recording, const fs::path& out) {
  ASSERT_EQ(ravon::test_support::run_logged({RAVON_VO_BINARY, "--asl", recording.string(), "--no-display",
                                             "--no-publish", "--output", (out / "replay").string()},
                                            out / "replay.log"),
            0)
      << text_of(out / "replay.log");
  const std::string replay_log = text_of(out / "replay.log");
  EXPECT_EQ(replay_log.find("odometry none"), std::string::npos) << replay_log;
  EXPECT_NE(replay_log.find("vision only 0,"), std::string::npos)
      << "every frame after the first had a prior";
  const std::string live_tum = text_of(out / "live" / "trajectory.tum");
  ASSERT_GT(std::count(live_tum.begin(), live_tum.end(), '\n'), 25);
  EXPECT_EQ(text_of(out / "replay" / "trajectory.tum"), live_tum)
      << "the replayed poses and stamps are the live run's";
  EXPECT_EQ(text_of(out / "replay" / "wheels.tum"), text_of(out / "live" / "wheels.tum"));
}

TEST(RavonVoRecordingReplay, ARecordingReplaysWithItsOdometryExtrinsicsAndAxesAsTheLiveRun) {
  const fs::path out = fs::temp_directory_path() / ("ravon_vo_replay_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  // The simulated rig, with extrinsics of its own: a recording that lost them would replay in other axes.
  const std::string rig_text = text_of(RAVON_SOURCE_DIR "/apps/rig/examples/sim.yaml") +
                               "\nextrinsics:\n  vehicle_from_camera:\n    translation_m: [0.4, -0.1, 1.2]\n"
                               "    pitch_deg: 4\n    yaw_deg: 2\n";
  { std::ofstream(out / "rig.yaml") << rig_text; }
  const fs::path recording = out / "recording";
  ASSERT_NO_FATAL_FAILURE(record_and_run_live(out, recording));
  ASSERT_NO_FATAL_FAILURE(expect_replay_as_live(recording, out));
  const std::string replay_tum = text_of(out / "replay" / "trajectory.tum");
  EXPECT_EQ(text_of(out / "replay" / "trajectory_vehicle.kitti"),
            text_of(out / "live" / "trajectory_vehicle.kitti"));

  // Every trajectory file says its frame: the TUM ones in their header, the KITTI one in its name.
  EXPECT_NE(first_line(replay_tum).find("# ravon-vo trajectory: world_from_vehicle"), std::string::npos)
      << first_line(replay_tum);
  const std::string wheels = text_of(out / "replay" / "wheels.tum");
  EXPECT_NE(first_line(wheels).find("# wheel odometry: world_from_vehicle"), std::string::npos)
      << first_line(wheels);

  // The recording's sensor.yaml holds the rig's extrinsics as T_BS, so that an ASL reader without the rig
  // file gets the vehicle's axes too.
  const auto rig = ravon::rig::parse_rig(rig_text, "rig.yaml", out);
  ASSERT_TRUE(rig && rig->vehicle_from_camera) << (rig ? "no extrinsics" : rig.error().message);
  const auto reader = ravon::mocks::recording::RecordingReader::open(recording);
  ASSERT_TRUE(reader) << reader.error().message;
  const auto stereo = reader->stereo();
  ASSERT_TRUE(stereo) << stereo.error().message;
  const ravon::hal::RigidTransform& t_bs = stereo->calibration.body_from_left;
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(t_bs.translation[i], rig->vehicle_from_camera->translation[i], 1e-12) << i;
  for (std::size_t i = 0; i < 9; ++i)
    EXPECT_NEAR(t_bs.rotation[i], rig->vehicle_from_camera->rotation[i], 1e-12) << i;
  fs::remove_all(out);
}

TEST(RavonVoRecordingReplay, ARecordingOfTheBuiltInWorldReplaysWithItsOdometryAsRavonVoSimRuns) {
  const fs::path out = fs::temp_directory_path() / ("ravon_vo_replay_sim_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  const fs::path recording = out / "recording";
  ASSERT_EQ(ravon::test_support::run_logged(
                {RAVON_RECORD_BINARY, "--sim", "--scenario", "loop", "--as-fast-as-possible", "--max-pairs",
                 "25", "-o", recording.string()},
                out / "record.log"),
            0)
      << text_of(out / "record.log");
  EXPECT_TRUE(fs::exists(recording / "rig.yaml")) << "the world's rig goes into the recording";
  ASSERT_EQ(
      ravon::test_support::run_logged({RAVON_VO_BINARY, "--sim", "loop", "--max-frames", "25", "--no-display",
                                       "--no-publish", "--output", (out / "live").string()},
                                      out / "live.log"),
      0)
      << text_of(out / "live.log");
  ASSERT_NO_FATAL_FAILURE(expect_replay_as_live(recording, out));
  fs::remove_all(out);
}

TEST(RavonVoRecordingReplay, ARecordingOfAPanningHeadReplaysWithTheUnitsReportsAsTheLiveRun) {
  const fs::path out = fs::temp_directory_path() / ("ravon_vo_replay_head_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  std::string rig_text = text_of(RAVON_SOURCE_DIR "/apps/rig/examples/sim.yaml");
  const std::string commented = "  # head: {profile: sinusoid";
  const std::size_t head = rig_text.find(commented);
  ASSERT_NE(head, std::string::npos) << "sim.yaml no longer shows the moving head";
  rig_text.replace(head, commented.size(), "  head: {profile: sinusoid");
  { std::ofstream(out / "rig.yaml") << rig_text; }
  const fs::path recording = out / "recording";
  ASSERT_NO_FATAL_FAILURE(record_and_run_live(out, recording));
  EXPECT_NE(text_of(out / "live.log").find("overruled by the filter 0,"), std::string::npos)
      << "the live run follows the head: " << text_of(out / "live.log");
  ASSERT_NO_FATAL_FAILURE(expect_replay_as_live(recording, out));
  EXPECT_EQ(text_of(out / "replay" / "trajectory_vehicle.kitti"),
            text_of(out / "live" / "trajectory_vehicle.kitti"));
  fs::remove_all(out);
}

}  // namespace
