#pragma once
// A bounded queue between two stage threads. What happens when it is full is the queue's policy:
//  - kBlock: the producer waits (finite sources: nothing may be lost, the source just slows down);
//  - kDropOldest: the oldest waiting item is dropped for the new one (live sources: the freshest frame wins);
//  - kDropNewest: the new item is dropped (live sources whose consumer must see a gapless run).
// Every drop is counted, so a slow stage shows up in the report instead of growing memory or latency.
// close() ends the stream: pushes fail from then on, and pop() drains what is left and then returns nothing.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

namespace ravon::pipeline {

enum class Overflow { kBlock, kDropOldest, kDropNewest };

inline const char* to_string(Overflow policy) {
  switch (policy) {
    case Overflow::kBlock:
      return "block";
    case Overflow::kDropOldest:
      return "drop-oldest";
    case Overflow::kDropNewest:
      return "drop-newest";
  }
  return "?";
}

struct QueueStatistics {
  std::uint64_t pushed = 0;    // items offered
  std::uint64_t dropped = 0;   // items lost to a full queue
  std::size_t high_water = 0;  // the most items that waited at once
};

template <typename T>
class BoundedQueue {
 public:
  BoundedQueue(std::string name, std::size_t capacity, Overflow policy)
      : name_(std::move(name)), capacity_(capacity > 0 ? capacity : 1), policy_(policy) {}
  BoundedQueue(const BoundedQueue&) = delete;
  BoundedQueue& operator=(const BoundedQueue&) = delete;

  // False once the queue is closed (the item is not taken); a dropped item still counts as pushed.
  bool push(T item) {
    return push(std::move(item), [](const T&) { return false; });
  }
  // As push(), but where the policy would drop an item that `keep(item)` holds on to (the oldest waiting, or
  // this one), it waits for room instead: for items held back on purpose, which must all get through.
  template <typename Keep>
  bool push(T item, Keep&& keep) {
    std::unique_lock lock(mutex_);
    const auto wait_for_room = [&] {
      if (policy_ == Overflow::kBlock) return true;
      if (items_.size() < capacity_) return false;
      return policy_ == Overflow::kDropOldest ? keep(items_.front()) : keep(item);
    };
    if (wait_for_room()) not_full_.wait(lock, [&] { return closed_ || items_.size() < capacity_; });
    if (closed_) return false;
    ++statistics_.pushed;
    if (items_.size() >= capacity_) {
      ++statistics_.dropped;
      if (policy_ == Overflow::kDropNewest) return true;
      items_.pop_front();
    }
    items_.push_back(std::move(item));
    if (items_.size() > statistics_.high_water) statistics_.high_water = items_.size();
    lock.unlock();
    not_empty_.notify_one();
    return true;
  }

  // The next item; nothing once the queue is closed and empty.
  std::optional<T> pop() {
    std::unique_lock lock(mutex_);
    not_empty_.wait(lock, [&] { return closed_ || !items_.empty(); });
    return take(lock);
  }

  // The same, giving up after `timeout` (nothing also when it timed out: check closed()).
  std::optional<T> pop_for(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    not_empty_.wait_for(lock, timeout, [&] { return closed_ || !items_.empty(); });
    return take(lock);
  }

  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    not_empty_.notify_all();
    not_full_.notify_all();
  }

  bool closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
  }
  QueueStatistics statistics() const {
    std::lock_guard lock(mutex_);
    return statistics_;
  }
  const std::string& name() const { return name_; }
  std::size_t capacity() const { return capacity_; }
  Overflow policy() const { return policy_; }

 private:
  std::optional<T> take(std::unique_lock<std::mutex>& lock) {
    if (items_.empty()) return std::nullopt;
    std::optional<T> item(std::move(items_.front()));
    items_.pop_front();
    lock.unlock();
    not_full_.notify_one();
    return item;
  }

  const std::string name_;
  const std::size_t capacity_;
  const Overflow policy_;
  mutable std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
  std::deque<T> items_;
  bool closed_ = false;
  QueueStatistics statistics_;
};

}  // namespace ravon::pipeline
