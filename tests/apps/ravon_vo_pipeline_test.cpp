// ravon-vo's pipeline on finite sources (every queue blocks: nothing lost, the same poses whatever the queue
// sizes) and on a live one whose last stage is slow (the queues drop, visibly and countably).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "pipeline/stop_signal.hpp"
#include "pipeline_run.hpp"
#include "pose_collector.hpp"
#include "ravon_vo_scripted_rig.hpp"
#include "rig/simulated_rig.hpp"
#include "rig_setup.hpp"

namespace ravon::apps {
namespace {

using namespace std::chrono_literals;

using testing::PoseCollector;

mocks::sim::SimConfig small_world() {
  mocks::sim::SimConfig config;
  config.rig.width = 320;
  config.rig.height = 240;
  config.rig.fx = config.rig.fy = 250;
  config.rig.cx = 159.5;
  config.rig.cy = 119.5;
  return config;
}

std::vector<PoseRecord> run_simulation(std::size_t queue_capacity, RunSummary& summary) {
  pipeline::clear_stop_request();
  auto setup = open_rig(rig::simulated_rig(small_world()));
  EXPECT_TRUE(setup) << setup.error().message;
  if (!setup) return {};
  setup->options.queue_capacity = queue_capacity;
  setup->options.max_frames = 40;
  PoseCollector sink;
  auto result = run_pipeline(*setup->frames, &*setup->priors, setup->feed.get(), setup->options, sink);
  EXPECT_TRUE(result) << result.error().message;
  if (result) summary = *result;
  return sink.records;
}

TEST(RavonVoPipeline, FiniteSourceLosesNothingAndGivesTheSamePosesWhateverTheQueueSize) {
  RunSummary tight, roomy;
  const std::vector<PoseRecord> a = run_simulation(1, tight);
  const std::vector<PoseRecord> b = run_simulation(8, roomy);
  ASSERT_EQ(a.size(), 40u);
  ASSERT_EQ(b.size(), 40u);
  for (const RunSummary* s : {&tight, &roomy}) {
    for (const QueueReport& q : s->queues) {
      EXPECT_EQ(q.policy, pipeline::Overflow::kBlock) << q.name;
      EXPECT_EQ(q.statistics.dropped, 0u) << q.name;
      EXPECT_EQ(q.statistics.pushed, 40u) << q.name;
    }
    EXPECT_EQ(s->vo_failures, 0u);
    EXPECT_EQ(s->vision_only, 0u) << "the simulated DSP covers every frame after the first";
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, i);
    EXPECT_EQ(a[i].t_ns, b[i].t_ns);
    EXPECT_TRUE(a[i].vehicle_pose.isApprox(b[i].vehicle_pose, 1e-9)) << "frame " << i;
  }
  // The odometry-filtered VO follows the simulated drive (the world's truth, relative to the first frame).
  const Eigen::Isometry3d truth = a.front().truth->inverse() * *a.back().truth;
  EXPECT_LT((a.back().vehicle_pose.translation() - truth.translation()).norm(),
            0.02 * truth.translation().norm() + 0.02);
}

TEST(RavonVoPipeline, WithTheOverlayOnTheOutputStageGetsEachFramesLeftImageAndTracksToDrawIt) {
  for (const bool overlay : {false, true}) {
    pipeline::clear_stop_request();
    auto setup = open_rig(rig::simulated_rig(small_world()));
    ASSERT_TRUE(setup) << setup.error().message;
    setup->options.max_frames = 5;
    setup->options.overlay = overlay;
    PoseCollector sink;
    ASSERT_TRUE(run_pipeline(*setup->frames, &*setup->priors, setup->feed.get(), setup->options, sink));
    ASSERT_EQ(sink.records.size(), 5u);
    for (const PoseRecord& record : sink.records) {
      if (!overlay) {
        EXPECT_TRUE(record.left_image.empty());
        EXPECT_TRUE(record.report.tracks.empty()) << "the per-track list travels only for the overlay";
        continue;
      }
      EXPECT_EQ(record.left_image.size(), cv::Size(320, 240));
      EXPECT_EQ(record.left_image.type(), CV_8UC1);
      if (record.index > 0) {
        EXPECT_GT(record.report.tracks.size(), 50u) << "frame " << record.index;
      }
    }
  }
}

TEST(RavonVoPipeline, LiveSourceWithASlowLastStageDropsFramesAndCountsEachDrop) {
  pipeline::clear_stop_request();
  auto world = mocks::sim::SimWorld::create(small_world());
  ASSERT_TRUE(world) << world.error().message;
  testing::Faults faults;
  faults.end_ns = 3'000'000'000;
  testing::Timeline timeline(faults, nullptr);
  auto camera = std::make_unique<testing::ScriptedCamera>(**world, timeline);
  const std::size_t delivered = camera->frames();
  timeline.begin();
  auto source = open_camera(std::move(camera), (*world)->calibration(), "scripted", 300ms);
  RunOptions options;
  options.queue_capacity = 2;
  options.camera_clock.transport_latency_ns = testing::ScriptedCamera::kLatencyNs;
  PoseCollector slow(250ms);  // the outputs keep up with 4 of the camera's 10 frames a second
  auto summary = run_pipeline(*source, nullptr, nullptr, options, slow);
  ASSERT_TRUE(summary) << summary.error().message;
  std::uint64_t dropped = 0;
  for (const QueueReport& q : summary->queues) {
    if (q.name == "vo->output") {
      EXPECT_EQ(q.statistics.dropped, 0u) << "poses are never dropped";
    } else {
      EXPECT_EQ(q.policy, pipeline::Overflow::kDropOldest);
      EXPECT_LE(q.statistics.high_water, 2u);
    }
    dropped += q.statistics.dropped;
  }
  EXPECT_GT(dropped, 0u);
  EXPECT_EQ(slow.records.size() + dropped, delivered);
  // The frames that waited for the camera clock's mapping at the start are counted, not timed.
  EXPECT_GT(summary->waited_for_clock, 0u);
  EXPECT_EQ(summary->exposure_to_pose.count + summary->waited_for_clock, slow.records.size());
  EXPECT_GT(summary->exposure_to_pose.p99_ms, 250.0) << "a slow stage shows in the latency";
}

}  // namespace
}  // namespace ravon::apps
