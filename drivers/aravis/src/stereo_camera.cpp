#include "drivers/aravis/stereo_camera.hpp"

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "camera_link.hpp"
#include "drivers/aravis/frame_pairer.hpp"

namespace ravon::aravis {
namespace {

// A fixed-capacity FIFO that drops its oldest element when full.
template <typename T>
class Ring {
 public:
  explicit Ring(int capacity) : slots_(static_cast<std::size_t>(std::max(capacity, 1))) {}
  bool empty() const { return count_ == 0; }
  // Returns false when it had to drop the oldest element to make room.
  bool push(T value) {
    const bool dropped = count_ == slots_.size();
    if (dropped) pop();
    slots_[(head_ + count_) % slots_.size()] = std::move(value);
    ++count_;
    return !dropped;
  }
  T pop() {
    T value = std::move(slots_[head_]);
    slots_[head_] = T{};
    head_ = (head_ + 1) % slots_.size();
    --count_;
    return value;
  }
  void clear() {
    while (!empty()) pop();
  }

 private:
  std::vector<T> slots_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

struct Arrival {
  Side side = Side::kLeft;
  hal::CameraFrame frame;
  bool restart = false;
};

}  // namespace

class AravisStereoCamera::Impl final : public FrameSink {
 public:
  explicit Impl(const StereoRigConfig& config)
      : config_(config),
        left_(Side::kLeft, config.left, config.transport, *this),
        right_(Side::kRight, config.right, config.transport, *this),
        pairer_(config.pairing),
        inbox_(2 * config.transport.buffers_per_camera),
        pairs_(config.pairing.output_queue) {}

  ~Impl() override { stop(); }

  hal::Status open() {
    if (auto status = left_.open(); !status) return status;
    return right_.open();
  }

  hal::Status start() {
    {
      std::lock_guard lock(mutex_);
      if (running_) return {};
      running_ = true;
    }
    pairing_thread_ = std::thread([this] { pair_loop(); });
    left_.start();
    right_.start();
    return {};
  }

  void stop() {
    left_.stop();
    right_.stop();
    {
      std::lock_guard lock(mutex_);
      running_ = false;
      inbox_.clear();
      pairs_.clear();
    }
    inbox_signal_.notify_all();
    pairs_signal_.notify_all();
    if (pairing_thread_.joinable()) pairing_thread_.join();
    std::lock_guard lock(pairer_mutex_);
    pairer_.reset(Side::kLeft);
    pairer_.reset(Side::kRight);
  }

  hal::Result<hal::StereoFrame> receive(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!running_)
      return hal::make_error(hal::ErrorCode::kStopped, "the Aravis stereo camera is not started");
    if (!pairs_signal_.wait_for(lock, timeout, [this] { return !pairs_.empty() || !running_; })) {
      if (left_.state() == ConnectionState::kLost || right_.state() == ConnectionState::kLost) {
        return hal::make_error(hal::ErrorCode::kDisconnected, lost_message());
      }
      return hal::make_error(hal::ErrorCode::kTimeout,
                             "no stereo pair within " + std::to_string(timeout.count()) + " ms");
    }
    if (!running_) return hal::make_error(hal::ErrorCode::kStopped, "the Aravis stereo camera was stopped");
    return pairs_.pop();
  }

  RigStatistics statistics() const {
    RigStatistics statistics;
    statistics.left = left_.statistics();
    statistics.right = right_.statistics();
    {
      std::lock_guard lock(pairer_mutex_);
      statistics.pairing = pairer_.statistics();
    }
    std::lock_guard lock(mutex_);
    statistics.pairing.overflow_pairs = overflow_pairs_;
    statistics.pairing.backlog_drops = inbox_overflow_;
    return statistics;
  }

  ConnectionState state(Side side) const { return side == Side::kLeft ? left_.state() : right_.state(); }

  void deliver(Side side, hal::CameraFrame frame) override { arrive(Arrival{side, std::move(frame), false}); }
  void restarted(Side side) override { arrive(Arrival{side, {}, true}); }

 private:
  void arrive(Arrival arrival) {
    {
      std::lock_guard lock(mutex_);
      if (!inbox_.push(std::move(arrival))) ++inbox_overflow_;
    }
    inbox_signal_.notify_one();
  }

  std::string lost_message() const {
    std::string message;
    for (const CameraLink* link : {&left_, &right_}) {
      if (link->state() != ConnectionState::kLost) continue;
      message += (message.empty() ? "" : "; ") + link->label() + " is lost, reconnecting";
    }
    return message;
  }

  void pair_loop() {
    std::unique_lock lock(mutex_);
    while (running_) {
      inbox_signal_.wait(lock, [this] { return !inbox_.empty() || !running_; });
      while (!inbox_.empty()) {
        Arrival arrival = inbox_.pop();
        lock.unlock();
        std::optional<hal::StereoFrame> pair;
        {
          std::lock_guard pairer_lock(pairer_mutex_);
          if (arrival.restart) {
            pairer_.reset(arrival.side);
          } else {
            pairer_.push(arrival.side, std::move(arrival.frame));
            pair = pairer_.pop();
          }
        }
        lock.lock();
        if (pair && running_) {
          if (!pairs_.push(std::move(*pair))) ++overflow_pairs_;
          pairs_signal_.notify_one();
        }
      }
    }
  }

  StereoRigConfig config_;
  CameraLink left_;
  CameraLink right_;

  mutable std::mutex pairer_mutex_;
  FramePairer pairer_;  // guarded by pairer_mutex_; driven by the pairing thread

  mutable std::mutex mutex_;
  std::condition_variable inbox_signal_;
  std::condition_variable pairs_signal_;
  bool running_ = false;
  Ring<Arrival> inbox_;
  Ring<hal::StereoFrame> pairs_;
  std::uint64_t overflow_pairs_ = 0;
  std::uint64_t inbox_overflow_ = 0;
  std::thread pairing_thread_;
};

hal::Result<std::unique_ptr<AravisStereoCamera>> AravisStereoCamera::open(const StereoRigConfig& config) {
  auto impl = std::make_unique<Impl>(config);
  if (auto status = impl->open(); !status) return tl::unexpected(status.error());
  return std::unique_ptr<AravisStereoCamera>(new AravisStereoCamera(std::move(impl)));
}

AravisStereoCamera::AravisStereoCamera(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
AravisStereoCamera::~AravisStereoCamera() = default;

hal::Status AravisStereoCamera::start() {
  return impl_->start();
}
void AravisStereoCamera::stop() {
  impl_->stop();
}
hal::Result<hal::StereoFrame> AravisStereoCamera::receive(std::chrono::milliseconds timeout) {
  return impl_->receive(timeout);
}

hal::CameraStatistics AravisStereoCamera::statistics() const {
  const RigStatistics rig = impl_->statistics();
  hal::CameraStatistics out;
  out.frames = rig.pairing.pairs - rig.pairing.overflow_pairs;
  out.drops = rig.left.incomplete + rig.left.timed_out + rig.left.other_failures + rig.right.incomplete +
              rig.right.timed_out + rig.right.other_failures + rig.pairing.unmatched_left +
              rig.pairing.unmatched_right + rig.pairing.overflow_pairs + rig.pairing.backlog_drops;
  out.errors = rig.left.losses + rig.right.losses;
  return out;
}

RigStatistics AravisStereoCamera::rig_statistics() const {
  return impl_->statistics();
}
ConnectionState AravisStereoCamera::state(Side side) const {
  return impl_->state(side);
}

}  // namespace ravon::aravis
