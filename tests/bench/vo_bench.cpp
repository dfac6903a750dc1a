// Times the stereo VO step and its stages at KITTI's 1226x370, on one and on two threads
// (cv::setNumThreads), with the two-frame estimator and with the window (estimator:0 and :1, in the same
// run), and counts heap allocations per step after warm-up (the window's Ceres problem allocates). Every
// malloc-family call in the process is counted (operator new and OpenCV's cv::fastMalloc both end there), by
// interposing glibc's allocator in this program.
//
//   RAVON_SHARED_DATA=../shared/data build/<dir>/tests/bench/vo_bench --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <vector>

#include "mocks/dataset/image_files.hpp"
#include "mocks/dataset/kitti.hpp"
#include "test_support/shared_data.hpp"
#include "vo/stereo_odometry.hpp"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
std::atomic<long> g_allocations{0};
}

extern "C" {
void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  return memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  *out = memalign(alignment, size);
  return *out == nullptr ? 12 : 0;
}
void free(void* p) {
  __libc_free(p);
}
}

namespace {

using namespace ravon;

struct Excerpt {
  hal::StereoCalibration calibration;
  std::vector<cv::Mat> left, right;
  std::vector<std::size_t> order;  // forth and back, so that no frame meets itself
};

const Excerpt* excerpt() {
  static const Excerpt* loaded = [] {
    static Excerpt e;
    const std::filesystem::path folder = test_support::shared_data() / "kitti/sequences/06";
    auto dataset = mocks::dataset::load_kitti_sequence(folder);
    if (!dataset) return static_cast<const Excerpt*>(nullptr);
    e.calibration = dataset->calibration;
    mocks::dataset::ImageFileReader reader;
    const std::size_t count = std::min<std::size_t>(dataset->pairs.size(), 25);
    for (std::size_t i = 0; i < count; ++i) {
      auto l = reader.read(dataset->pairs[i].left_file);
      auto r = reader.read(dataset->pairs[i].right_file);
      if (!l || !r) return static_cast<const Excerpt*>(nullptr);
      auto mat = [](const hal::Image& im) {
        return cv::Mat(im.height(), im.width(), CV_8UC1, const_cast<std::uint8_t*>(im.data()), im.stride())
            .clone();
      };
      e.left.push_back(mat(*l));
      e.right.push_back(mat(*r));
    }
    for (std::size_t i = 0; i < count; ++i) e.order.push_back(i);
    for (std::size_t i = count - 2; i > 0; --i) e.order.push_back(i);
    return static_cast<const Excerpt*>(&e);
  }();
  return loaded;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void BM_VoStep(benchmark::State& state) {
  const Excerpt* e = excerpt();
  if (e == nullptr) {
    state.SkipWithError("KITTI 06 excerpt not found (set RAVON_SHARED_DATA)");
    return;
  }
  cv::setNumThreads(static_cast<int>(state.range(0)));
  vo::OdometryParams params;
  params.estimator = state.range(1) == 1 ? vo::Estimator::kWindow : vo::Estimator::kTwoFrame;
  auto odometry = vo::StereoOdometry::create(e->calibration, params);
  if (!odometry) {
    state.SkipWithError(odometry.error().message.c_str());
    return;
  }
  std::size_t next = 0;
  auto step = [&] {
    const std::size_t i = e->order[next++ % e->order.size()];
    return odometry->step(e->left[i], e->right[i], next);
  };
  for (std::size_t i = 0; i < e->order.size(); ++i) step();  // warm-up: buffers reach their size

  std::vector<double> total, pyramid, track, stereo, ransac, refine, detect, window;
  long failures = 0;
  const long allocations_before = g_allocations.load();
  for (auto _ : state) {
    const vo::StepResult result = step();
    benchmark::DoNotOptimize(result);
    failures += result.ok ? 0 : 1;
    const vo::StageTimes& t = odometry->report().times;
    total.push_back(t.total_ms);
    pyramid.push_back(t.pyramid_ms);
    track.push_back(t.track_ms);
    stereo.push_back(t.stereo_ms);
    ransac.push_back(t.ransac_ms);
    refine.push_back(t.refine_ms);
    detect.push_back(t.detect_ms);
    window.push_back(odometry->report().window.solve_ms);
  }
  const long allocations = g_allocations.load() - allocations_before;
  state.counters["allocs_per_step"] =
      static_cast<double>(allocations) / static_cast<double>(state.iterations());
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["median_ms"] = median(total);
  state.counters["pyramid_ms"] = median(pyramid);
  state.counters["track_ms"] = median(track);
  state.counters["stereo_ms"] = median(stereo);
  state.counters["ransac_ms"] = median(ransac);
  state.counters["refine_ms"] = median(refine);
  state.counters["detect_ms"] = median(detect);
  state.counters["window_ms"] = median(window);
  cv::setNumThreads(-1);
}

}  // namespace

BENCHMARK(BM_VoStep)
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->ArgNames({"threads", "estimator"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

BENCHMARK_MAIN();
