// Playback and recording throughput on the real KITTI 06 excerpt (RAVON_SHARED_DATA, else
// <source>/../shared/data): pairs per second decoded from PNG, and pairs per second written as a recording.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "mocks/dataset/kitti.hpp"
#include "mocks/dataset/playback_stereo_camera.hpp"
#include "mocks/recording/recording_writer.hpp"
#include "test_support/shared_data.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ravon;

fs::path kitti_sequence() {
  return test_support::shared_data() / "kitti" / "sequences" / "06";
}

void BM_KittiPlayback(benchmark::State& state) {
  auto dataset = mocks::dataset::load_kitti_sequence(kitti_sequence());
  if (!dataset) {
    state.SkipWithError(dataset.error().message.c_str());
    return;
  }
  std::int64_t pairs = 0;
  for (auto _ : state) {
    mocks::dataset::PlaybackStereoCamera camera(*dataset);
    if (!camera.start()) {
      state.SkipWithError("start failed");
      break;
    }
    while (auto frame = camera.receive(std::chrono::milliseconds(0))) {
      benchmark::DoNotOptimize(frame->left.image.data());
      ++pairs;
    }
  }
  state.SetItemsProcessed(pairs);
}
BENCHMARK(BM_KittiPlayback)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RecordingWrite(benchmark::State& state) {
  auto dataset = mocks::dataset::load_kitti_sequence(kitti_sequence());
  if (!dataset) {
    state.SkipWithError(dataset.error().message.c_str());
    return;
  }
  mocks::dataset::PlaybackStereoCamera camera(*dataset);
  (void)camera.start();
  std::vector<hal::StereoFrame> frames;
  while (auto frame = camera.receive(std::chrono::milliseconds(0))) frames.push_back(std::move(*frame));
  std::string pattern = (fs::temp_directory_path() / "ravon-dataset-bench-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    state.SkipWithError("mkdtemp failed");
    return;
  }
  const fs::path folder = pattern;
  std::int64_t written = 0;
  int run = 0;
  for (auto _ : state) {
    auto writer = mocks::recording::RecordingWriter::create(folder / std::to_string(run++));
    if (!writer || !writer->write_calibration(dataset->calibration)) {
      state.SkipWithError("cannot create the recording");
      break;
    }
    for (const auto& frame : frames) {
      if (auto status = writer->write_stereo_frame(frame); !status) {
        state.SkipWithError(status.error().message.c_str());
        break;
      }
      ++written;
    }
  }
  state.SetItemsProcessed(written);
  fs::remove_all(folder);
}
BENCHMARK(BM_RecordingWrite)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
