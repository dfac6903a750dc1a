// ravon-vo --map as a user runs it: the simulated track's local map in map.csv and map_final.png, and the
// grid on /local_map read back by a DDS reader in this process.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <thread>
#include <vector>

#include "drivers/dds/occupancy_grid_conversion.hpp"
#include "drivers/dds/qos.hpp"
#include "drivers/dds/topic.hpp"
#include "drivers/dds/topic_names.hpp"
#include "test_support/logged_child.hpp"

namespace {

namespace fs = std::filesystem;
namespace dds = ravon::drivers::dds;
using namespace std::chrono_literals;

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

fs::path fresh_folder(const std::string& name) {
  const fs::path out = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  return out;
}

int count_pixels(const cv::Mat& bgr, const cv::Vec3b& colour) {
  int n = 0;
  for (auto it = bgr.begin<cv::Vec3b>(); it != bgr.end<cv::Vec3b>(); ++it) n += *it == colour ? 1 : 0;
  return n;
}

TEST(RavonVoMap, WritesMapCsvAndATopViewWithObstaclesAndFreeSpace) {
  const fs::path out = fresh_folder("ravon_vo_map");
  ASSERT_EQ(ravon::test_support::run_logged(
                {RAVON_VO_BINARY, "--sim", "track20", "--map", "--map-png-every", "1", "--no-display",
                 "--no-publish", "--max-frames", "60", "--output", (out / "run").string()},
                out / "run.log"),
            0)
      << "see " << out / "run.log";

  const std::vector<std::string> rows = lines_of(out / "run" / "map.csv");
  ASSERT_GE(rows.size(), 3u) << "a header and at least two map updates";
  EXPECT_EQ(rows.front().rfind("sequence,t_ns,stereo_ms,insert_ms,project_ms,total_ms,points,", 0), 0u);
  bool summary = false;
  for (const std::string& line : lines_of(out / "run.log")) {
    if (!line.starts_with("map: ")) continue;
    summary = true;
    // A finite source played as fast as it goes waits for the map: every due frame is mapped.
    EXPECT_NE(line.find(", 0 frames replaced"), std::string::npos) << line;
  }
  EXPECT_TRUE(summary) << "the end-of-run summary has no map line; see " << out / "run.log";

  bool periodic = false;
  for (const auto& entry : fs::directory_iterator(out / "run")) {
    const std::string name = entry.path().filename().string();
    periodic = periodic || (name.starts_with("map_") && name != "map_final.png" && name.ends_with(".png"));
  }
  EXPECT_TRUE(periodic) << "--map-png-every 1 wrote no map_<frame>.png";

  const cv::Mat picture = cv::imread((out / "run" / "map_final.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(picture.empty()) << "no map_final.png";
  EXPECT_GT(count_pixels(picture, {0, 0, 0}), 0) << "no occupied (black) cells";
  EXPECT_GT(count_pixels(picture, {255, 255, 255}), 0) << "no free (white) cells";
  fs::remove_all(out);
}

TEST(RavonVoMap, PublishesTheGridOnLocalMap) {
  setenv("CYCLONEDDS_URI", "file://" RAVON_SOURCE_DIR "/drivers/dds/config/loopback.xml", 1);
  const fs::path out = fresh_folder("ravon_vo_map_dds");
  const std::string prefix = "/ravon_vo_map_test_" + std::to_string(getpid());
  const std::string map_topic = prefix + "/local_map";
  std::ofstream(out / "rig.yaml") << "source:\n  kind: sim\n  scenario: track20\n"
                                     "can:\n  backend: none\n"
                                     "map:\n  enabled: true\n"
                                     "dds:\n  vo_topic: "
                                  << prefix << "/vo/odom\n  status_topic: " << prefix
                                  << "/vo/status\n  tf_topic: " << prefix << "/tf\n  map_topic: " << map_topic
                                  << "\n";

  auto participant = dds::Participant::create();
  ASSERT_TRUE(participant) << participant.error().message;
  auto topic =
      dds::Topic<dds::OccupancyGridMsg>::create(*participant, dds::dds_topic_name(map_topic).value());
  ASSERT_TRUE(topic) << topic.error().message;
  auto reader = dds::Reader<dds::OccupancyGridMsg>::create(*participant, *topic, dds::QosProfile::kMap);
  ASSERT_TRUE(reader) << reader.error().message;

  const pid_t vo = ravon::test_support::spawn_logged(
      {RAVON_VO_BINARY, "--config", (out / "rig.yaml").string(), "--no-display", "--max-frames", "40",
       "--output", (out / "run").string()},
      out / "run.log");
  std::size_t grids = 0, bad = 0;
  const auto check = [&](const dds::OccupancyGridMsg& got, const dds_sample_info_t&) {
    ++grids;
    const auto grid = dds::occupancy_grid_from_ros(got);
    ASSERT_TRUE(grid) << grid.error().message;
    EXPECT_EQ(grid->frame_id, "odom");
    EXPECT_GT(grid->width, 0u);
    EXPECT_EQ(grid->cells.size(), std::size_t{grid->width} * grid->height);
    for (const std::int8_t cell : grid->cells) bad += cell == -1 || cell == 0 || cell == 100 ? 0 : 1;
  };
  int status = 0;
  for (pid_t done = 0; done == 0; std::this_thread::sleep_for(10ms)) {
    done = waitpid(vo, &status, WNOHANG);
    ASSERT_TRUE(reader->take(check));
  }
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "see " << out / "run.log";
  EXPECT_GE(grids, 1u) << "no grid on " << map_topic << "; see " << out / "run.log";
  EXPECT_EQ(bad, 0u) << "cells other than -1, 0 and 100";
  EXPECT_GE(lines_of(out / "run" / "map.csv").size(), 2u) << "map.enabled in the rig file ran no map";
  fs::remove_all(out);
}

}  // namespace
