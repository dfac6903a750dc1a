// The programs as a user runs them: ravon-record stops cleanly on SIGTERM with its files flushed and
// reports what it wrote; ravon-replay plays a recording into the pipeline, and its CAN frames out through
// an SLCAN adapter emulated on a pty with their original spacing.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "../aravis/child_process.hpp"
#include "drivers/can/slcan_bus.hpp"
#include "fake_stereo/loopback_address.hpp"
#include "mocks/recording/recording_reader.hpp"
#include "mocks/recording/recording_writer.hpp"
#include "record_fixtures.hpp"

namespace ravon::record::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A program started with its stdout and stderr in a file.
class Program {
 public:
  Program(const std::vector<std::string>& args, const fs::path& log) : log_(log) {
    pid_ = ::fork();
    if (pid_ == 0) {
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      std::vector<char*> argv;
      for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~Program() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void signal(int number) const { ::kill(pid_, number); }
  // The exit status, or -1 when it did not exit normally within `timeout`.
  int wait(std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(20ms);
    }
    return -1;
  }
  std::string output() const {
    std::ifstream in(log_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  fs::path log_;
  pid_t pid_ = -1;
  bool exited_ = false;
};

std::uint64_t number_after(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  if (at == std::string::npos) return ~0ULL;
  return std::stoull(text.substr(at + label.size()));
}

TEST(RavonRecord, StopsCleanlyOnSigtermWithEveryWrittenPairReadable) {
  TempFolder temp;
  const fs::path root = temp.path() / "synthetic";
  Program record({RAVON_RECORD, "--synthetic", "--width", "320", "--height", "240", "--fps", "30", "--frames",
                  "100000", "-o", root.string()},
                 temp.path() / "record.log");
  // Stop it once it has written some pairs (a sanitizer build starts slowly), well before its end.
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  const auto rows = [&] {
    std::ifstream csv(root / "cam0" / "data.csv");
    return std::count(std::istreambuf_iterator<char>(csv), std::istreambuf_iterator<char>(), '\n');
  };
  while (rows() < 12 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(50ms);
  record.signal(SIGTERM);
  const int status = record.wait(30s);
  const std::string output = record.output();
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("stopped by signal; files flushed"), std::string::npos) << output;
  const std::uint64_t written = number_after(output, "pairs       offered ");
  EXPECT_NE(output.find("dropped 0"), std::string::npos) << output;
  auto stereo = mocks::recording::RecordingReader::open(root)->stereo();
  ASSERT_TRUE(stereo) << stereo.error().message;
  EXPECT_GT(stereo->pairs.size(), 5u);
  EXPECT_EQ(stereo->pairs.size(), written) << output;
}

TEST(RavonRecord, RefusesAFolderThatHoldsFilesAndNamesIt) {
  TempFolder temp;
  std::ofstream(temp.path() / "old.txt") << "x";
  Program record({RAVON_RECORD, "--synthetic", "--frames", "3", "-o", temp.path().string()},
                 temp.path() / "log");
  EXPECT_EQ(record.wait(30s), 2);
  EXPECT_NE(record.output().find(temp.path().string() + " already holds files"), std::string::npos)
      << record.output();
}

// A recording of DSP frames 10 ms apart, written directly.
fs::path can_recording(const fs::path& root, std::size_t samples) {
  auto writer = mocks::recording::RecordingWriter::create(root);
  EXPECT_TRUE(writer);
  auto bus = dsp_bus([&] {
    std::vector<hal::WheelSample> list(samples);
    for (std::size_t i = 0; i < samples; ++i) {
      const auto n = static_cast<std::int64_t>(i);
      list[i].sequence = static_cast<std::uint32_t>(i);
      list[i].ticks = {3 * n, 3 * n, 4 * n, 4 * n};
      list[i].stamps.device = {10'000ULL * i, 1'000'000, 32};
      list[i].stamps.host_arrival.ns = 5'000'000'000 + 10'000'000 * n;
    }
    return list;
  }());
  EXPECT_TRUE(bus->start());
  while (auto frame = bus->receive(0ms)) EXPECT_TRUE(writer->write_can_frame(*frame));
  return root;
}

TEST(RavonReplay, PlaysTheCanFramesOutThroughAnEmulatedSlcanAdapterWithTheirTiming) {
  TempFolder temp;
  const fs::path recording = can_recording(temp.path() / "can", 100);  // 300 frames over 0.99 s
  auto recorded = mocks::recording::RecordingReader::open(recording)->can_frames();
  ASSERT_TRUE(recorded);
  const fs::path link = temp.path() / "slcan";
  Program replay({RAVON_REPLAY, recording.string(), "--bench", "--no-images", "--slcan-pty", link.string()},
                 temp.path() / "replay.log");
  for (int i = 0; i < 200 && !fs::exists(link); ++i) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(fs::exists(link)) << replay.output();
  drivers::can::SlcanBus bus({link.string(), 500'000, true, 1s});
  ASSERT_TRUE(bus.start());
  std::vector<hal::CanFrame> received;
  while (received.size() < recorded->size()) {
    auto frame = bus.receive(3s);
    ASSERT_TRUE(frame) << "after " << received.size() << " frames: " << frame.error().message << "\n"
                       << replay.output();
    received.push_back(*frame);
  }
  EXPECT_EQ(replay.wait(10s), 0) << replay.output();
  bus.stop();
  for (std::size_t i = 0; i < received.size(); ++i) {
    EXPECT_EQ(received[i].id, (*recorded)[i].id) << "frame " << i;
    EXPECT_EQ(received[i].length, (*recorded)[i].length) << "frame " << i;
    EXPECT_EQ(received[i].data, (*recorded)[i].data) << "frame " << i;
  }
  // Frames played with their original timing cannot arrive faster than they were recorded. The SLCAN bus
  // may have opened a little after the replay began, so the first frames may come in a burst: the
  // second half's span is the measure.
  const std::size_t half = received.size() / 2;
  const std::int64_t recorded_ns = recorded->back().received.ns - (*recorded)[half].received.ns;
  const std::int64_t replayed_ns = received.back().received.ns - received[half].received.ns;
  EXPECT_GE(replayed_ns, recorded_ns * 9 / 10);
  EXPECT_LE(replayed_ns, recorded_ns + 2'000'000'000);
  EXPECT_NE(replay.output().find("300 of 300 frames sent"), std::string::npos) << replay.output();
}

struct TumPose {
  double t_s = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// A TUM file's poses, without its header lines.
std::vector<TumPose> tum_poses(const fs::path& file) {
  std::vector<TumPose> poses;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    double t = 0, x = 0, y = 0, z = 0, qx = 0, qy = 0, qz = 0, qw = 1;
    row >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
    TumPose pose{t};
    pose.pose.translation() = Eigen::Vector3d(x, y, z);
    pose.pose.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    poses.push_back(pose);
  }
  return poses;
}

// The simulated world's recording carries its rig (wheels), so the replay writes the wheel trajectory
// beside the VO's, both in the vehicle's axes: over the drive they moved alike.
TEST(RavonReplay, PlaysARecordingIntoThePipelineAndWritesTheTrajectories) {
  TempFolder temp;
  const fs::path root = temp.path() / "sim";
  Program record({RAVON_RECORD, "--sim", "--as-fast-as-possible", "--max-pairs", "30", "-o", root.string()},
                 temp.path() / "record.log");
  ASSERT_EQ(record.wait(300s), 0) << record.output();
  const fs::path out = temp.path() / "out";
  Program replay({RAVON_REPLAY, root.string(), "--output", out.string()}, temp.path() / "replay.log");
  ASSERT_EQ(replay.wait(120s), 0) << replay.output();
  EXPECT_NE(replay.output().find("replayed 30 pairs"), std::string::npos) << replay.output();
  const std::vector<TumPose> vo = tum_poses(out / "vo_tum.txt");
  ASSERT_EQ(vo.size(), 30u);
  const std::vector<TumPose> wheels = tum_poses(out / "wheel_tum.txt");
  ASSERT_GT(wheels.size(), 30u) << "no wheel trajectory: the recording lost its rig";
  // The recording holds the DSP's samples of the whole drive, at 100 Hz: the ones at the first and last pair.
  const auto wheels_at = [&wheels](double t_s) {
    return std::lower_bound(wheels.begin(), wheels.end(), t_s,
                            [](const TumPose& p, double t) { return p.t_s < t; })
        ->pose;
  };
  ASSERT_LT(vo.back().t_s, wheels.back().t_s);
  const Eigen::Vector3d wheels_moved =
      (wheels_at(vo.front().t_s).inverse() * wheels_at(vo.back().t_s)).translation();
  const Eigen::Vector3d vo_moved = (vo.front().pose.inverse() * vo.back().pose).translation();
  EXPECT_GT(wheels_moved.x(), 0.5) << "the vehicle drives forward";
  EXPECT_LT((vo_moved - wheels_moved).norm(), 0.15 * wheels_moved.norm())
      << "VO moved " << vo_moved.transpose() << ", the wheels " << wheels_moved.transpose();
}

// The bench as bench.yaml describes it, all from the command line: ravon-fake-stereo serving the simulated
// world, ravon-replay playing DSP frames through an SLCAN adapter emulated on a pty, and ravon-record with
// a rig file naming both.
TEST(RavonRecord, RecordsTheBenchFromARigFileWithGigeCamerasAndSlcan) {
  for (const char* address : {"127.0.22.1", "127.0.22.2"}) {
    if (auto status = fake_stereo::ensure_local_address(address); !status)
      GTEST_SKIP() << "no loopback address for the fake cameras: " << status.error().message;
  }
  TempFolder temp;
  const fs::path can = can_recording(temp.path() / "can", 100);
  const fs::path link = temp.path() / "slcan";
  aravis::testing::ChildProcess cameras = aravis::testing::ChildProcess::start(
      {RAVON_FAKE_STEREO, "--left-address", "127.0.22.1", "--right-address", "127.0.22.2", "--left-serial",
       "RIGREC-L", "--right-serial", "RIGREC-R", "--source", "sim", "--max-frames", "10"},
      "ready", 180s);
  ASSERT_TRUE(cameras.running()) << cameras.output();
  Program adapter({RAVON_REPLAY, can.string(), "--bench", "--no-images", "--slcan-pty", link.string()},
                  temp.path() / "replay.log");
  for (int i = 0; i < 200 && !fs::exists(link); ++i) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(fs::exists(link)) << adapter.output();
  const fs::path rig = temp.path() / "bench.yaml";
  fs::copy_file(fs::path(RAVON_SOURCE_DIR) / "apps/rig/examples/bench_calibration.yaml",
                temp.path() / "bench_calibration.yaml");
  std::ofstream(rig) << R"(name: record-test-bench
source: {kind: gige}
cameras:
  left: {id: RIGREC-L, pixel_format: Mono8}
  right: {id: RIGREC-R, pixel_format: Mono8}
  transport: {loopback: true, frame_timeout_ms: 1500}
  pairing: {clock: device, tolerance_ms: 2}
calibration: {format: opencv, path: bench_calibration.yaml}
extrinsics:
  vehicle_from_camera: {translation_m: [0.5, 0.15, 1.5], pitch_deg: 5.729578}
can: {backend: slcan, device: )"
                     << link.string() << R"(, bitrate: 500000}
wheels: {mode: four_wheel, wheel_radius_m: 0.32, ticks_per_revolution: 2048, wheelbase_m: 1.6, track_m: 1.2}
)";
  const fs::path root = temp.path() / "bench";
  Program record({RAVON_RECORD, "--config", rig.string(), "--duration", "4", "-o", root.string()},
                 temp.path() / "record.log");
  ASSERT_EQ(record.wait(60s), 0) << record.output();
  EXPECT_EQ(adapter.wait(10s), 0) << adapter.output();
  const std::string output = record.output();
  EXPECT_NE(output.find("CAN frames  offered 300, written 300, dropped 0"), std::string::npos) << output;
  EXPECT_NE(output.find("wheel samples 100, odometry rows 100"), std::string::npos) << output;

  auto reader = mocks::recording::RecordingReader::open(root);
  ASSERT_TRUE(reader) << reader.error().message;
  auto stereo = reader->stereo();
  ASSERT_TRUE(stereo) << stereo.error().message;
  EXPECT_GE(stereo->pairs.size(), 10u) << "4 s at the simulated world's 10 Hz";
  EXPECT_EQ(stereo->pairs.size(), number_after(output, "pairs       offered ")) << output;
  auto frames = reader->can_frames();
  ASSERT_TRUE(frames) << frames.error().message;
  ASSERT_EQ(frames->size(), 300u);
  EXPECT_EQ(frames->front().stamp_source, hal::StampSource::kUserSpace);
  EXPECT_TRUE(frames->front().adapter_time.has_value()) << "the SLCAN adapter's own stamps are kept";
  EXPECT_TRUE(fs::is_regular_file(root / "rig.yaml"));
  EXPECT_TRUE(fs::is_regular_file(root / "bench_calibration.yaml"));
  EXPECT_TRUE(fs::is_regular_file(root / "odometry0" / "data.csv"));
}

}  // namespace
}  // namespace ravon::record::testing
