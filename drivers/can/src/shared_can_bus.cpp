#include "drivers/can/shared_can_bus.hpp"

#include <algorithm>
#include <condition_variable>

namespace ravon::drivers::can {

// One endpoint's queue: frames and the bus's errors in arrival order, in a ring allocated once. Frames
// take at most `capacity` slots. An error is not queued right after another of its code, so capacity + 1
// more slots hold the errors between the frames (a bus alternating between two errors with none of this
// endpoint's frames between could still fill it: the errors beyond are not queued).
class SharedCanBus::Mailbox {
 public:
  Mailbox(std::vector<std::uint32_t> identifiers, std::size_t capacity)
      : identifiers_(std::move(identifiers)), capacity_(capacity), slots_(2 * capacity + 1) {
    std::sort(identifiers_.begin(), identifiers_.end());
    identifiers_.erase(std::unique(identifiers_.begin(), identifiers_.end()), identifiers_.end());
  }

  bool takes(std::uint32_t id) const {
    return identifiers_.empty() || std::binary_search(identifiers_.begin(), identifiers_.end(), id);
  }

  void open(const std::optional<hal::Error>& ended) {
    std::scoped_lock lock(mutex_);
    started_ = true;
    ended_ = ended;
  }

  void close() {
    {
      std::scoped_lock lock(mutex_);
      started_ = false;
      ended_.reset();
      size_ = frames_ = 0;
    }
    changed_.notify_all();
  }

  bool started() const {
    std::scoped_lock lock(mutex_);
    return started_;
  }

  void push_frame(const hal::CanFrame& frame) {
    {
      std::scoped_lock lock(mutex_);
      if (frames_ == capacity_) {
        ++dropped_;
        return;
      }
      slot(size_++) = frame;
      ++frames_;
      ++taken_;
    }
    changed_.notify_one();
  }

  void push_error(const hal::Error& error) {
    {
      std::scoped_lock lock(mutex_);
      if (error.code == hal::ErrorCode::kEndOfStream) {
        ended_ = error;
      } else if (size_ < slots_.size() &&
                 (size_ == 0 || slot(size_ - 1).has_value() || slot(size_ - 1).error().code != error.code)) {
        slot(size_++) = tl::unexpected(error);
      }
    }
    changed_.notify_all();
  }

  hal::Result<hal::CanFrame> receive(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [this] { return !started_ || size_ > 0 || ended_; });
    if (!started_) return hal::make_error(hal::ErrorCode::kStopped, "shared CAN bus: endpoint not started");
    if (size_ > 0) {
      hal::Result<hal::CanFrame> next = std::move(slot(0));
      head_ = (head_ + 1) % slots_.size();
      --size_;
      if (next) --frames_;
      return next;
    }
    if (ended_) return tl::unexpected(*ended_);
    return hal::make_error(hal::ErrorCode::kTimeout, "shared CAN bus: no frame");
  }

  // frames: those this endpoint's filter took; drops: those its full queue refused.
  hal::CanStatistics statistics() const {
    std::scoped_lock lock(mutex_);
    return {.frames = taken_, .drops = dropped_, .errors = 0};
  }

 private:
  hal::Result<hal::CanFrame>& slot(std::size_t i) { return slots_[(head_ + i) % slots_.size()]; }

  std::vector<std::uint32_t> identifiers_;  // sorted; empty: every identifier
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<hal::Result<hal::CanFrame>> slots_;
  std::size_t head_ = 0, size_ = 0, frames_ = 0;
  bool started_ = false;
  std::optional<hal::Error> ended_;
  std::uint64_t taken_ = 0, dropped_ = 0;
};

class SharedCanBus::Endpoint final : public hal::CanBus {
 public:
  Endpoint(std::shared_ptr<SharedCanBus> shared, std::vector<std::uint32_t> identifiers)
      : shared_(std::move(shared)), mailbox_(std::move(identifiers), shared_->config_.queue_capacity) {}
  ~Endpoint() override { stop(); }
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;

  hal::Status start() override { return shared_->attach(mailbox_); }
  void stop() override { shared_->detach(mailbox_); }
  hal::Result<hal::CanFrame> receive(std::chrono::milliseconds timeout) override {
    return mailbox_.receive(timeout);
  }
  hal::Status send(const hal::CanFrame& frame) override {
    if (!mailbox_.started())
      return hal::make_error(hal::ErrorCode::kStopped, "shared CAN bus: endpoint not started");
    return shared_->send(frame);
  }
  hal::BusState state() const override { return shared_->bus_->state(); }
  // The bus's own drops and errors, plus the frames this endpoint's full queue dropped.
  hal::CanStatistics statistics() const override {
    const hal::CanStatistics bus = shared_->bus_->statistics();
    hal::CanStatistics own = mailbox_.statistics();
    own.drops += bus.drops;
    own.errors = bus.errors;
    return own;
  }

 private:
  std::shared_ptr<SharedCanBus> shared_;
  Mailbox mailbox_;
};

hal::Result<std::shared_ptr<SharedCanBus>> SharedCanBus::create(std::unique_ptr<hal::CanBus> bus,
                                                                SharedCanBusConfig config) {
  if (!bus) return hal::make_error(hal::ErrorCode::kConfig, "shared CAN bus: no bus to share");
  if (config.queue_capacity == 0)
    return hal::make_error(hal::ErrorCode::kConfig, "shared CAN bus: queue_capacity must be at least 1");
  return std::shared_ptr<SharedCanBus>(new SharedCanBus(std::move(bus), config));
}

SharedCanBus::SharedCanBus(std::unique_ptr<hal::CanBus> bus, SharedCanBusConfig config)
    : bus_(std::move(bus)), config_(config) {}

// Every endpoint holds this object, so none is started any more and the reader has stopped.
SharedCanBus::~SharedCanBus() = default;

std::unique_ptr<hal::CanBus> SharedCanBus::endpoint(std::vector<std::uint32_t> identifiers) {
  return std::make_unique<Endpoint>(shared_from_this(), std::move(identifiers));
}

hal::Status SharedCanBus::attach(Mailbox& mailbox) {
  std::scoped_lock lifecycle(lifecycle_mutex_);
  if (mailbox.started()) return {};
  if (started_ == 0) {
    if (auto started = bus_->start(); !started) return started;
    std::scoped_lock lock(mailboxes_mutex_);
    ended_.reset();
  }
  {
    std::scoped_lock lock(mailboxes_mutex_);
    mailbox.open(ended_);
    mailboxes_.push_back(&mailbox);
  }
  if (started_++ == 0) reader_ = std::jthread([this](const std::stop_token& stop) { read(stop); });
  return {};
}

void SharedCanBus::detach(Mailbox& mailbox) {
  std::scoped_lock lifecycle(lifecycle_mutex_);
  if (!mailbox.started()) return;
  {
    std::scoped_lock lock(mailboxes_mutex_);
    std::erase(mailboxes_, &mailbox);
  }
  mailbox.close();
  if (--started_ > 0) return;
  reader_.request_stop();
  bus_->stop();  // wakes a reader waiting in receive()
  reader_.join();
}

hal::Status SharedCanBus::send(const hal::CanFrame& frame) {
  std::scoped_lock lock(send_mutex_);
  return bus_->send(frame);
}

void SharedCanBus::read(const std::stop_token& stop) {
  hal::ErrorCode last_error = hal::ErrorCode::kTimeout;  // kTimeout: the last receive was no error
  std::mutex pause_mutex;
  std::condition_variable_any pause;
  while (!stop.stop_requested()) {
    auto frame = bus_->receive(config_.poll);
    if (frame) {
      last_error = hal::ErrorCode::kTimeout;
      deliver(*frame);
      continue;
    }
    const hal::ErrorCode code = frame.error().code;
    if (code == hal::ErrorCode::kTimeout) continue;
    if (stop.stop_requested()) return;
    post(frame.error());
    if (code == hal::ErrorCode::kEndOfStream) return;
    // A bus that keeps failing at once (an adapter gone for good) must not spin this thread.
    if (last_error == code) {
      std::unique_lock lock(pause_mutex);
      pause.wait_for(lock, stop, config_.poll, [] { return false; });
    }
    last_error = code;
  }
}

void SharedCanBus::deliver(const hal::CanFrame& frame) {
  std::scoped_lock lock(mailboxes_mutex_);
  for (Mailbox* mailbox : mailboxes_) {
    if (mailbox->takes(frame.id)) mailbox->push_frame(frame);
  }
}

void SharedCanBus::post(const hal::Error& error) {
  std::scoped_lock lock(mailboxes_mutex_);
  if (error.code == hal::ErrorCode::kEndOfStream) ended_ = error;
  for (Mailbox* mailbox : mailboxes_) mailbox->push_error(error);
}

}  // namespace ravon::drivers::can
