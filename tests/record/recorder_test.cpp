// The recorder on its own: nothing dropped at the KITTI image size and 30 fps with generous queues, a full
// disk stops it with an error naming the file and leaves a readable recording, and the pairs come out in
// order whatever order the encoder threads finish in.
#include "record/recorder.hpp"

#include <gtest/gtest.h>

#include <atomic>

#include "mocks/dataset/playback_stereo_camera.hpp"
#include "mocks/recording/recording_reader.hpp"
#include "record/capture.hpp"
#include "record_fixtures.hpp"

namespace ravon::record::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::vector<hal::WheelSample> wheel_samples(std::size_t count) {
  std::vector<hal::WheelSample> samples(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto n = static_cast<std::int64_t>(i);
    samples[i].sequence = static_cast<std::uint32_t>(i);
    samples[i].ticks = {5 * n, 5 * n, 6 * n, 6 * n};
    samples[i].stamps.device = {10'000ULL * i + 3, 1'000'000, 32};
    samples[i].stamps.host_arrival.ns = 1'000'000'000 + 10'000'000 * n;
  }
  return samples;
}

TEST(Recorder, DropsNothingAtTwiceKittiSizeAndThirtyFramesPerSecond) {
  SyntheticSourceOptions synthetic;  // 1241 x 376 Mono8, 30 fps
  synthetic.frames = 150;            // 5 s
  auto sources = open_synthetic_sources(synthetic);
  ASSERT_TRUE(sources) << sources.error().message;
  sources->can = dsp_bus(wheel_samples(500));
  TempFolder temp;
  RecorderOptions options;
  options.pair_slots = 128;  // generous: 4 s of pairs may wait on a loaded machine
  options.encoder_threads = 2;
  auto recorder = Recorder::create(temp.path() / "kitti-size", sources->calibration, options);
  ASSERT_TRUE(recorder) << recorder.error().message;
  const std::atomic<bool> stop{false};
  auto capture = run_capture(*sources, **recorder, stop, {});
  ASSERT_TRUE(capture) << capture.error().message;
  const RecorderReport report = (*recorder)->finish();
  ASSERT_FALSE(report.failure) << report.failure->message;
  EXPECT_TRUE(capture->source_ended);
  EXPECT_EQ(report.pairs.offered, synthetic.frames);
  EXPECT_EQ(report.pairs.written, synthetic.frames);
  EXPECT_EQ(report.pairs.dropped, 0u);
  EXPECT_EQ(report.can_frames.written, 1500u);
  EXPECT_EQ(report.can_frames.dropped, 0u);
  RecordProperty("pairs_per_second",
                 std::to_string(static_cast<double>(report.pairs.written) / report.seconds));
  RecordProperty("encode_ms_per_pair",
                 std::to_string(1000 * report.encode_seconds / static_cast<double>(report.pairs.written)));

  auto stereo = mocks::recording::RecordingReader::open(temp.path() / "kitti-size")->stereo();
  ASSERT_TRUE(stereo) << stereo.error().message;
  ASSERT_EQ(stereo->pairs.size(), synthetic.frames);
  for (std::size_t i = 0; i < stereo->pairs.size(); ++i) {
    EXPECT_EQ(stereo->pairs[i].sequence, i) << "pairs are written in the order they were offered";
  }
}

TEST(Recorder, RefusesAndCountsPairsBeyondItsSlots) {
  SyntheticSourceOptions synthetic;
  synthetic.width = 640;
  synthetic.height = 480;
  synthetic.distinct = 4;
  auto sources = open_synthetic_sources(synthetic);
  ASSERT_TRUE(sources);
  TempFolder temp;
  RecorderOptions options;
  options.pair_slots = 2;
  options.encoder_threads = 1;
  auto recorder = Recorder::create(temp.path() / "small", sources->calibration, options);
  ASSERT_TRUE(recorder);
  ASSERT_TRUE(sources->camera->start());
  std::size_t refused = 0;
  for (int i = 0; i < 20; ++i) {
    auto pair = sources->camera->receive(1s);
    ASSERT_TRUE(pair) << pair.error().message;
    // Offered at once, faster than one encoder can keep up with.
    for (int k = 0; k < 3; ++k) {
      hal::StereoFrame copy = *pair;
      for (hal::CameraFrame* side : {&copy.left, &copy.right}) side->stamps.host_arrival.ns += k;
      refused += (*recorder)->offer_pair(copy) ? 0 : 1;
    }
  }
  const RecorderReport report = (*recorder)->finish();
  EXPECT_EQ(report.pairs.offered, 60u);
  EXPECT_GT(refused, 0u);
  EXPECT_EQ(report.pairs.dropped, refused);
  EXPECT_EQ(report.pairs.written + report.pairs.dropped, report.pairs.offered);
  EXPECT_EQ(report.pairs_refused, 0u);
}

TEST(RecorderFullDisk, StopsWithTheFileNamedAndKeepsEverythingWrittenReadable) {
  TempFolder temp;
  TmpfsMount disk(temp.path() / "disk", "3m");
  if (!disk.error().empty())
    GTEST_SKIP() << "cannot mount a 3 MiB tmpfs here (" << disk.error() << "); needs root";
  SyntheticSourceOptions synthetic;
  synthetic.rate_hz = 200;
  synthetic.frames = 2000;
  auto sources = open_synthetic_sources(synthetic);
  ASSERT_TRUE(sources) << sources.error().message;
  sources->can = dsp_bus(wheel_samples(5000));
  const fs::path root = temp.path() / "disk" / "recording";
  auto recorder = Recorder::create(root, sources->calibration, {});
  ASSERT_TRUE(recorder) << recorder.error().message;
  const std::atomic<bool> stop{false};
  auto capture = run_capture(*sources, **recorder, stop, {});
  ASSERT_TRUE(capture) << capture.error().message;
  const RecorderReport report = (*recorder)->finish();

  ASSERT_TRUE(report.failure) << "3 MiB cannot hold 2000 pairs";
  EXPECT_EQ(report.failure->code, hal::ErrorCode::kIo);
  EXPECT_NE(report.failure->message.find("No space left on device"), std::string::npos)
      << report.failure->message;
  EXPECT_NE(report.failure->message.find(root.string()), std::string::npos) << report.failure->message;
  EXPECT_FALSE(capture->source_ended) << "the capture stops at the error";
  EXPECT_GT(report.pairs.written, 3u);
  EXPECT_LT(report.pairs.written, synthetic.frames);
  EXPECT_EQ(report.pairs.written + report.pairs.dropped, report.pairs.offered);
  EXPECT_FALSE((*recorder)->offer_pair({})) << "a stopped recording refuses more";

  auto reader = mocks::recording::RecordingReader::open(root);
  ASSERT_TRUE(reader) << reader.error().message;
  auto stereo = reader->stereo();
  ASSERT_TRUE(stereo) << stereo.error().message;
  ASSERT_EQ(stereo->pairs.size(), report.pairs.written);
  mocks::dataset::PlaybackStereoCamera camera(std::move(*stereo));
  ASSERT_TRUE(camera.start());
  for (std::uint64_t i = 0; i < report.pairs.written; ++i) {
    auto pair = camera.receive(0ms);
    ASSERT_TRUE(pair) << "pair " << i << ": " << pair.error().message;
  }
  auto can = reader->can_frames();
  ASSERT_TRUE(can) << can.error().message;
  EXPECT_EQ(can->size(), report.can_frames.written);
  auto samples = reader->wheel_samples();
  ASSERT_TRUE(samples) << samples.error().message;
  EXPECT_EQ(samples->size(), report.wheel_samples);
}

}  // namespace
}  // namespace ravon::record::testing
