#pragma once
// Runs body(k) for k in [0, count) on OpenCV's thread pool. cv::parallel_for_ with a lambda wraps it in a
// std::function, which allocates on every call; this body is passed by reference and allocates nothing.
#include <opencv2/core/utility.hpp>

#if defined(__SANITIZE_THREAD__)  // GCC
#define RAVON_TSAN 1
#elif defined(__has_feature)  // Clang
#if __has_feature(thread_sanitizer)
#define RAVON_TSAN 1
#endif
#endif
#if defined(RAVON_TSAN)
#include <sanitizer/tsan_interface.h>
#define RAVON_TSAN_EDGE(call, key) call(key)
#else
#define RAVON_TSAN_EDGE(call, key) static_cast<void>(key)
#endif

namespace ravon::vo {

template <typename Body>
void parallel_chunks(int count, const Body& body) {
  // OpenCV's pool (TBB on Debian) is not instrumented, so ThreadSanitizer cannot see that every chunk
  // starts after this call and ends before it returns. These two edges say so, and no more: chunks that
  // run at the same time stay unordered, so a race between them is still reported. The loop object's
  // address and the byte after it are the edges' keys (taking an address reads no memory).
  class Loop final : public cv::ParallelLoopBody {
   public:
    explicit Loop(const Body& body) : body_(body) {}
    void operator()(const cv::Range& range) const override {
      RAVON_TSAN_EDGE(__tsan_acquire, fork_key());
      for (int k = range.start; k < range.end; ++k) body_(k);
      RAVON_TSAN_EDGE(__tsan_release, join_key());
    }
    void* fork_key() const { return const_cast<Loop*>(this); }
    void* join_key() const { return reinterpret_cast<char*>(fork_key()) + 1; }

   private:
    const Body& body_;
  };
  const Loop loop(body);
  RAVON_TSAN_EDGE(__tsan_release, loop.fork_key());
  cv::parallel_for_(cv::Range(0, count), loop, count);
  RAVON_TSAN_EDGE(__tsan_acquire, loop.join_key());
}

}  // namespace ravon::vo

#undef RAVON_TSAN_EDGE
#undef RAVON_TSAN
