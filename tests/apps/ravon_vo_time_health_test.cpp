// ravon-vo's device clocks on /time_health, read back by a DDS reader in this process: the camera's mapping,
// and the DSP's and the pan/tilt unit's where ravon-vo reads those devices itself (the simulated world on its
// mock bus), once a second of image time, each ready and stamped on this host's system clock.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include "drivers/dds/qos.hpp"
#include "drivers/dds/status_conversion.hpp"
#include "drivers/dds/topic.hpp"
#include "drivers/dds/topic_names.hpp"
#include "test_support/logged_child.hpp"
#include "timesync/system_clock.hpp"

namespace {

namespace fs = std::filesystem;
namespace dds = ravon::drivers::dds;
using namespace std::chrono_literals;

struct Seen {
  std::size_t messages = 0;
  dds::TimeHealth last;
};

// Runs ravon-vo on the simulated track (its cameras on the panning unit when `head`) and collects what it
// put on its private /time_health, by clock.
std::map<std::string, Seen> run_and_read(const std::string& name, bool head) {
  setenv("CYCLONEDDS_URI", "file://" RAVON_SOURCE_DIR "/drivers/dds/config/loopback.xml", 1);
  const fs::path out = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  const std::string prefix = "/" + name + "_" + std::to_string(getpid());
  const std::string health_topic = prefix + "/time_health";
  std::ofstream(out / "rig.yaml") << "source:\n  kind: sim\n  scenario: track20\n"
                                  << (head ? "  head: {profile: sinusoid, pan_amplitude_deg: 30}\n" : "")
                                  << "can:\n  backend: mock\n"
                                     "wheels: {mode: four_wheel, wheel_radius_m: 0.32, ticks_per_revolution: "
                                     "2048, wheelbase_m: 1.6, track_m: 1.2}\n"
                                     "dds:\n  vo_topic: "
                                  << prefix << "/vo/odom\n  status_topic: " << prefix
                                  << "/vo/status\n  tf_topic: " << prefix
                                  << "/tf\n  time_health_topic: " << health_topic << "\n";

  std::map<std::string, Seen> seen;
  auto participant = dds::Participant::create();
  EXPECT_TRUE(participant) << participant.error().message;
  if (!participant) return seen;
  auto topic =
      dds::Topic<dds::TimeHealthMsg>::create(*participant, dds::dds_topic_name(health_topic).value());
  EXPECT_TRUE(topic) << topic.error().message;
  if (!topic) return seen;
  auto reader = dds::Reader<dds::TimeHealthMsg>::create(*participant, *topic, dds::QosProfile::kStatus);
  EXPECT_TRUE(reader) << reader.error().message;
  if (!reader) return seen;

  const std::int64_t started_ns = ravon::timesync::system_now().ns;
  const pid_t vo = ravon::test_support::spawn_logged(
      {RAVON_VO_BINARY, "--config", (out / "rig.yaml").string(), "--no-display", "--max-frames", "45",
       "--output", (out / "run").string()},
      out / "run.log");
  const auto take = [&](const dds::TimeHealthMsg& message, const dds_sample_info_t&) {
    auto health = dds::time_health_from_ros(message);
    ASSERT_TRUE(health) << health.error().message;
    Seen& clock = seen[health->clock];
    ++clock.messages;
    clock.last = *health;
  };
  int status = 0;
  for (pid_t done = 0; done == 0; std::this_thread::sleep_for(10ms)) {
    done = waitpid(vo, &status, WNOHANG);
    EXPECT_TRUE(reader->take(take));
  }
  EXPECT_TRUE(reader->take(take));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "see " << out / "run.log";
  for (const auto& [clock, state] : seen) {
    EXPECT_GE(state.last.stamp.ns, started_ns) << clock << ": stamped on this host's system clock";
    EXPECT_LE(state.last.stamp.ns, ravon::timesync::system_now().ns) << clock;
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(out);
  return seen;
}

void expect_ready(const std::map<std::string, Seen>& seen, const std::string& clock) {
  const auto found = seen.find(clock);
  ASSERT_NE(found, seen.end()) << "no clock " << clock << " on /time_health";
  const Seen& state = found->second;
  // 45 frames are 4.5 s of image time: a message a second from the first frame on.
  EXPECT_GE(state.messages, 4u) << clock;
  EXPECT_TRUE(state.last.ready) << clock;
  EXPECT_GT(state.last.samples, 0u) << clock;
  EXPECT_GT(state.last.error_bound_ns, 0) << clock;
  EXPECT_LT(state.last.error_bound_ns, 10'000'000) << clock;
  EXPECT_EQ(state.last.resets, 0u) << clock;
  std::printf("%s: %zu messages, ready, error bound %.3f ms after %llu samples\n", clock.c_str(),
              state.messages, static_cast<double>(state.last.error_bound_ns) * 1e-6,
              static_cast<unsigned long long>(state.last.samples));
}

TEST(RavonVoTimeHealth, PublishesTheCameraAndTheDspClocks) {
  const auto seen = run_and_read("ravon_vo_time_health", false);
  expect_ready(seen, "camera");
  expect_ready(seen, "dsp");
  EXPECT_EQ(seen.count("ptu"), 0u) << "fixed cameras have no unit";
  EXPECT_EQ(seen.size(), 2u);
}

TEST(RavonVoTimeHealth, WithThePanTiltUnitPublishesItsClockToo) {
  const auto seen = run_and_read("ravon_vo_time_health_head", true);
  expect_ready(seen, "camera");
  expect_ready(seen, "dsp");
  expect_ready(seen, "ptu");
  EXPECT_EQ(seen.size(), 3u);
}

}  // namespace
