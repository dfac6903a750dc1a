#include "map_mailbox.hpp"

#include <utility>

namespace ravon::apps {

bool MapMailbox::take(MapRequest& into) {
  std::unique_lock lock(mutex_);
  ready_.wait(lock, [this] { return full_ || closed_; });
  if (!full_) return false;
  std::swap(into, slot_);
  full_ = false;
  lock.unlock();
  taken_.notify_one();
  return true;
}

void MapMailbox::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
  taken_.notify_all();
}

std::uint64_t MapMailbox::replaced() const {
  std::lock_guard lock(mutex_);
  return replaced_;
}

}  // namespace ravon::apps
