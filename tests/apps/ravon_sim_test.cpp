// ravon-sim, run as a user would: the recording it writes reads back with the stamps, truth and wheel data
// of the same simulated world.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "mocks/recording/recording_reader.hpp"
#include "mocks/sim/world.hpp"

namespace ravon {
namespace {

namespace fs = std::filesystem;

class RavonSim : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("ravon_sim_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  int run(const std::string& arguments) const {
    return std::system((std::string(RAVON_SIM_BINARY) + " " + arguments + " >/dev/null 2>&1").c_str());
  }
  fs::path root_;
};

TEST_F(RavonSim, RecordingReadsBackAsTheSameWorld) {
  ASSERT_EQ(run("--frames 4 --width 160 --height 120 --coverage 0.2 --seed 7 -o " + root_.string()), 0);

  mocks::sim::SimConfig config;
  config.seed = 7;
  config.rig.width = 160;
  config.rig.height = 120;
  config.rig.cx = 79.5;
  config.rig.cy = 59.5;
  config.disturbers.coverage = 0.2;
  auto world = mocks::sim::SimWorld::create(config);
  ASSERT_TRUE(world) << world.error().message;

  auto reader = mocks::recording::RecordingReader::open(root_);
  ASSERT_TRUE(reader) << reader.error().message;
  auto stereo = reader->stereo();
  ASSERT_TRUE(stereo) << stereo.error().message;
  ASSERT_EQ(stereo->pairs.size(), 4u);
  EXPECT_EQ(stereo->calibration.left.width, 160);
  EXPECT_DOUBLE_EQ(stereo->calibration.left.fx, (*world)->calibration().left.fx);
  EXPECT_EQ(stereo->ground_truth.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(stereo->pairs[i].left_stamps.device, (*world)->frame_stamps(i).device) << "frame " << i;
    EXPECT_EQ(stereo->pairs[i].left_stamps.host_arrival, (*world)->frame_stamps(i).host_arrival)
        << "frame " << i;
  }

  auto wheels = reader->wheel_samples();
  ASSERT_TRUE(wheels) << wheels.error().message;
  ASSERT_FALSE(wheels->empty());
  const auto expected = (*world)->wheels().up_to((*world)->frame_true_ns(3));
  ASSERT_EQ(wheels->size(), expected.size());
  EXPECT_EQ(wheels->back().ticks, expected.back().ticks);
  EXPECT_EQ(wheels->back().stamps.device, expected.back().stamps.device);

  auto can = reader->can_frames();
  ASSERT_TRUE(can) << can.error().message;
  EXPECT_EQ(can->size(), 3 * wheels->size()) << "the DSP sends three frames per sample";
  auto masks = reader->mask_entries();
  ASSERT_TRUE(masks) << masks.error().message;
  EXPECT_EQ(masks->size(), 4u);
}

TEST_F(RavonSim, RefusesToWriteIntoAnExistingRecording) {
  fs::create_directories(root_);
  std::ofstream(root_ / "something") << "x";
  EXPECT_NE(run("--frames 1 --width 64 --height 48 -o " + root_.string()), 0);
  EXPECT_FALSE(fs::exists(root_ / "cam0"));
}

TEST_F(RavonSim, RejectsAnUnknownScenario) {
  EXPECT_NE(run("--scenario moon -o " + root_.string()), 0);
}

}  // namespace
}  // namespace ravon
