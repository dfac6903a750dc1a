#pragma once
// The buffers of one streaming session, lent out as zero-copy hal::Images. A lent buffer goes back into
// its stream when the last copy of the image lets go. The image's keep-alive uses a control block that
// lives in the buffer's own slot, so lending allocates nothing per frame.
#include <arv.h>

#include <atomic>
#include <cstddef>
#include <memory>

#include "glib_ptr.hpp"
#include "hal/image.hpp"

namespace ravon::aravis {

class BufferPool : public std::enable_shared_from_this<BufferPool> {
 public:
  // Allocates `count` buffers of `payload` bytes and pushes them into `stream`.
  static std::shared_ptr<BufferPool> create(ArvStream* stream, std::size_t payload, int count);

  // Wraps a buffer popped from the stream; the buffer must come from this pool.
  hal::Image lend(ArvBuffer* buffer, int width, int height, hal::PixelFormat format);
  // Returns a popped buffer that will not be lent (incomplete, failed).
  void give_back(ArvBuffer* buffer) { arv_stream_push_buffer(stream_.get(), buffer); }

  // Large enough for libstdc++'s and libc++'s shared_ptr control block with a deleter and allocator.
  static constexpr std::size_t kControlBlockBytes = 96;

 private:
  struct Slot {
    alignas(std::max_align_t) std::byte control_block[kControlBlockBytes];
    ArvBuffer* buffer = nullptr;
    // Hands the slot from the thread that let the image go to the streaming thread that lends it next.
    // Aravis's queues order the two as well, but with GLib futexes that ThreadSanitizer cannot see.
    std::atomic<bool> lent{false};
  };
  template <typename T>
  friend class SlotAllocator;

  explicit BufferPool(ArvStream* stream);
  void requeue(std::size_t slot);

  GObjectPtr<ArvStream> stream_;  // a reference of our own: lent images keep the stream alive
  std::unique_ptr<Slot[]> slots_;
  std::size_t slot_count_ = 0;
};

}  // namespace ravon::aravis
