// ravon-vo on a dataset with a truncated PNG: the pair counts as a lost frame, the run says which file, the
// VO tracks across it as across a live camera gap, and the run goes on to the end (issue 21, defect 6).
// The dataset is the simulated world written out in KITTI's layout.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "mocks/sim/world.hpp"
#include "pipeline/stop_signal.hpp"
#include "pipeline_run.hpp"
#include "pose_collector.hpp"

namespace ravon::apps {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kFrames = 20;
constexpr std::size_t kTruncated = 10;

void write_png(const fs::path& file, const hal::Image& image) {
  const cv::Mat mat(image.height(), image.width(), CV_8UC1, const_cast<std::uint8_t*>(image.data()),
                    image.stride());
  ASSERT_TRUE(cv::imwrite(file.string(), mat)) << file;
}

// <root>/sequences/00: image_0, image_1, calib.txt and times.txt from the simulated world's first frames.
fs::path write_kitti_sequence(const fs::path& root) {
  mocks::sim::SimConfig config;
  config.rig.width = 320;
  config.rig.height = 240;
  config.rig.fx = config.rig.fy = 250;
  config.rig.cx = 159.5;
  config.rig.cy = 119.5;
  auto world = mocks::sim::SimWorld::create(config);
  EXPECT_TRUE(world) << world.error().message;
  const fs::path sequence = root / "sequences" / "00";
  fs::create_directories(sequence / "image_0");
  fs::create_directories(sequence / "image_1");
  std::ofstream times(sequence / "times.txt");
  times << std::setprecision(12);
  for (std::size_t i = 0; i < kFrames; ++i) {
    auto frame = (*world)->next_frame();
    EXPECT_TRUE(frame) << frame.error().message;
    char name[16];
    std::snprintf(name, sizeof name, "%06zu.png", i);
    write_png(sequence / "image_0" / name, frame->stereo.left.image);
    write_png(sequence / "image_1" / name, frame->stereo.right.image);
    times << static_cast<double>(frame->truth.true_ns) * 1e-9 << "\n";
  }
  const hal::CameraIntrinsics& k = (*world)->calibration().left;
  const double tx = k.fx * (*world)->calibration().right_from_left.translation[0];
  std::ofstream calib(sequence / "calib.txt");
  calib << std::setprecision(12);
  calib << "P0: " << k.fx << " 0 " << k.cx << " 0 0 " << k.fy << " " << k.cy << " 0 0 0 1 0\n"
        << "P1: " << k.fx << " 0 " << k.cx << " " << tx << " 0 " << k.fy << " " << k.cy << " 0 0 0 1 0\n";
  return sequence;
}

std::vector<PoseRecord> run(const fs::path& sequence, RunSummary& summary) {
  pipeline::clear_stop_request();
  auto source = open_dataset(sequence);
  EXPECT_TRUE(source) << source.error().message;
  if (!source) return {};
  testing::PoseCollector sink;
  auto result = run_pipeline(**source, nullptr, nullptr, RunOptions{}, sink);
  EXPECT_TRUE(result) << result.error().message;
  if (result) summary = *result;
  return sink.records;
}

TEST(RavonVoUnreadableImage, ATruncatedPngIsALostFrameTheVoTracksAcross) {
  const fs::path root = fs::temp_directory_path() / ("ravon_vo_unreadable_" + std::to_string(getpid()));
  const fs::path sequence = write_kitti_sequence(root);
  RunSummary intact_summary;
  const std::vector<PoseRecord> intact = run(sequence, intact_summary);
  ASSERT_EQ(intact.size(), kFrames);

  const fs::path truncated = sequence / "image_0" / "000010.png";
  fs::resize_file(truncated, fs::file_size(truncated) / 2);
  RunSummary summary;
  ::testing::internal::CaptureStdout();  // spdlog's default logger
  const std::vector<PoseRecord> records = run(sequence, summary);
  const std::string log = ::testing::internal::GetCapturedStdout();

  ASSERT_EQ(records.size(), kFrames) << "the run went on to the end";
  EXPECT_FALSE(summary.error);
  EXPECT_EQ(summary.unreadable_images, 1u);
  EXPECT_NE(log.find(truncated.string()), std::string::npos) << "the log names the file: " << log;
  const PoseRecord& lost = records[kTruncated];
  EXPECT_TRUE(lost.camera_lost);
  EXPECT_EQ(lost.t_ns, intact[kTruncated].t_ns) << "the lost frame keeps its stamp";
  const PoseRecord& after = records[kTruncated + 1];
  EXPECT_TRUE(after.tracked_across_gap);
  EXPECT_TRUE(after.vo_ok);
  for (std::size_t i = 1; i < records.size(); ++i) EXPECT_GT(records[i].t_ns, records[i - 1].t_ns) << i;
  // Tracked across the lost frame, the run ends where the intact one does.
  const double apart =
      (records.back().camera_pose.translation() - intact.back().camera_pose.translation()).norm();
  const double travelled = intact.back().camera_pose.translation().norm();
  EXPECT_GT(travelled, 0.5);
  EXPECT_LT(apart, 0.02 * travelled + 0.01) << "apart " << apart << " m after " << travelled << " m";
  fs::remove_all(root);
}

}  // namespace
}  // namespace ravon::apps
