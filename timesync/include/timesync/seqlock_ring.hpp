#pragma once
// A fixed ring of trivially copyable samples, written by one thread and read by any number of others
// without locks. Sample n lives in slot n % capacity until the writer overwrites it.
//
// Memory ordering: one seqlock per slot, in the fence-free form (no std::atomic_thread_fence, which
// ThreadSanitizer does not model; see Boehm, "Can seqlocks get along with programming language memory
// models?", 2012):
//  - writer, sample n into slot n % capacity: sequence.store(2n+1, relaxed); each payload word
//    .store(release); sequence.store(2n+2, release); then published.store(n+1, release).
//  - reader of sample n: s1 = sequence.load(acquire), which must be 2n+2; each payload word .load(acquire);
//    s2 = sequence.load(relaxed). A word from a newer write carries (by its release/acquire pair) that
//    write's 2n'+1 into s2, so s2 != s1 exposes any mixed copy; only a copy with s2 == s1 is used, and
//    otherwise sample n counts as evicted.
// The payload lives in atomic words, so a torn read is detected and is never a data race. The writer never
// waits for a reader. On x86 the release stores and acquire loads are plain moves.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

namespace ravon::timesync {

template <typename Sample>
class SeqlockRing {
  static_assert(std::is_trivially_copyable_v<Sample>, "the payload is copied as raw words");

 public:
  explicit SeqlockRing(std::size_t capacity) : slots_(capacity) {}

  std::size_t capacity() const { return slots_.size(); }

  // Writer only.
  void push(const Sample& sample) {
    std::array<std::uint64_t, kWords> words{};
    std::memcpy(static_cast<void*>(words.data()), static_cast<const void*>(&sample), sizeof sample);
    const std::uint64_t index = written_;
    Slot& slot = slots_[index % slots_.size()];
    slot.sequence.store(2 * index + 1, std::memory_order_relaxed);
    for (std::size_t i = 0; i < kWords; ++i) slot.words[i].store(words[i], std::memory_order_release);
    slot.sequence.store(2 * index + 2, std::memory_order_release);
    written_ = index + 1;
    published_.store(written_, std::memory_order_release);
  }

  // Any thread: how many samples were pushed, so the newest is sample pushed() - 1.
  std::uint64_t pushed() const { return published_.load(std::memory_order_acquire); }

  // Any thread: copies sample `index` into `out`; false (out unchanged) when the writer has overwritten its
  // slot or is writing it now.
  bool read(std::uint64_t index, Sample& out) const {
    const Slot& slot = slots_[index % slots_.size()];
    const std::uint64_t before = slot.sequence.load(std::memory_order_acquire);
    if (before != 2 * index + 2) return false;
    std::array<std::uint64_t, kWords> words{};
    for (std::size_t i = 0; i < kWords; ++i) words[i] = slot.words[i].load(std::memory_order_acquire);
    if (slot.sequence.load(std::memory_order_relaxed) != before) return false;
    std::memcpy(static_cast<void*>(&out), static_cast<const void*>(words.data()), sizeof out);
    return true;
  }

 private:
  static constexpr std::size_t kWords = (sizeof(Sample) + 7) / 8;
  struct alignas(64) Slot {
    std::atomic<std::uint64_t> sequence{0};
    std::array<std::atomic<std::uint64_t>, kWords> words{};
  };

  std::vector<Slot> slots_;
  std::atomic<std::uint64_t> published_{0};
  std::uint64_t written_ = 0;  // writer-local
};

}  // namespace ravon::timesync
