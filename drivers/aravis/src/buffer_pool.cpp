#include "buffer_pool.hpp"

#include <algorithm>
#include <cstdint>

namespace ravon::aravis {

// The allocator of a lent image's control block: it hands out the slot's storage, and re-queues the
// buffer only in deallocate(), after the control block is gone. Re-queuing earlier (in the deleter) would
// let the stream thread lend the same slot again while the old control block still occupies it.
template <typename T>
class SlotAllocator {
 public:
  using value_type = T;

  SlotAllocator(std::shared_ptr<BufferPool> pool, std::size_t slot) : pool_(std::move(pool)), slot_(slot) {}
  template <typename U>
  explicit SlotAllocator(const SlotAllocator<U>& other) : pool_(other.pool_), slot_(other.slot_) {}

  T* allocate(std::size_t n) {
    static_assert(sizeof(T) <= BufferPool::kControlBlockBytes, "control block does not fit its slot");
    static_assert(alignof(T) <= alignof(std::max_align_t));
    if (n != 1) throw std::bad_alloc();
    return reinterpret_cast<T*>(pool_->slots_[slot_].control_block);
  }
  void deallocate(T*, std::size_t) { pool_->requeue(slot_); }

  template <typename U>
  bool operator==(const SlotAllocator<U>& other) const {
    return pool_ == other.pool_ && slot_ == other.slot_;
  }

 private:
  template <typename U>
  friend class SlotAllocator;
  std::shared_ptr<BufferPool> pool_;
  std::size_t slot_;
};

namespace {
struct KeepPixels {
  void operator()(const void*) const {}
};
}  // namespace

BufferPool::BufferPool(ArvStream* stream)
    : stream_(GObjectPtr<ArvStream>(ARV_STREAM(g_object_ref(stream)))) {}

std::shared_ptr<BufferPool> BufferPool::create(ArvStream* stream, std::size_t payload, int count) {
  std::shared_ptr<BufferPool> pool(new BufferPool(stream));
  pool->slot_count_ = static_cast<std::size_t>(std::max(count, 1));
  pool->slots_ = std::make_unique<Slot[]>(pool->slot_count_);
  for (std::size_t i = 0; i < pool->slot_count_; ++i) {
    // The slot index rides along as the buffer's user data.
    ArvBuffer* buffer = arv_buffer_new_full(
        payload, nullptr, reinterpret_cast<gpointer>(static_cast<std::uintptr_t>(i)), nullptr);
    pool->slots_[i].buffer = buffer;
    arv_stream_push_buffer(stream, buffer);  // the stream owns it from here on
  }
  return pool;
}

void BufferPool::requeue(std::size_t slot) {
  slots_[slot].lent.store(false, std::memory_order_release);
  arv_stream_push_buffer(stream_.get(), slots_[slot].buffer);
}

hal::Image BufferPool::lend(ArvBuffer* buffer, int width, int height, hal::PixelFormat format) {
  const auto slot = reinterpret_cast<std::uintptr_t>(arv_buffer_get_user_data(buffer));
  // Acquire: the last holder's release in requeue() happens before this lending.
  slots_[slot].lent.exchange(true, std::memory_order_acquire);
  std::size_t size = 0;
  const auto* data = static_cast<const std::uint8_t*>(arv_buffer_get_image_data(buffer, &size));
  std::shared_ptr<const void> keep_alive(data, KeepPixels{}, SlotAllocator<char>(shared_from_this(), slot));
  return hal::Image::wrap(data, width, height, static_cast<std::size_t>(width) * hal::bytes_per_pixel(format),
                          format, std::move(keep_alive));
}

}  // namespace ravon::aravis
