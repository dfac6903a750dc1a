#include "odometry_input/odometry_feed.hpp"

#include <spdlog/spdlog.h>

#include "drivers/dds/host_clock.hpp"
#include "source_pump.hpp"

namespace ravon::odometry_input {
namespace {

using drivers::dds::host_now;

constexpr std::size_t kMaxGapsKept = 1024;

hal::Result<std::unique_ptr<timesync::OdometryHistory>> make_history(const FeedConfig& config) {
  if (config.silent_after_ns <= 0 || config.gap_flag_hold_ns < 0) {
    return hal::make_error(
        hal::ErrorCode::kConfig,
        "odometry feed: silent_after_ns must be positive and gap_flag_hold_ns not negative");
  }
  return timesync::OdometryHistory::create(config.history);
}

}  // namespace

const char* to_string(FeedState state) {
  switch (state) {
    case FeedState::kWaiting:
      return "waiting";
    case FeedState::kOk:
      return "ok";
    case FeedState::kSilent:
      return "silent";
    case FeedState::kGap:
      return "gap";
    case FeedState::kEnded:
      return "ended";
  }
  return "?";
}

OdometryFeed::OdometryFeed(std::unique_ptr<timesync::OdometryHistory> history, const FeedConfig& config)
    : config_(config), history_(std::move(history)), started_(host_now()) {}

hal::Result<std::unique_ptr<OdometryFeed>> OdometryFeed::start(std::unique_ptr<OdometrySource> source,
                                                               const FeedConfig& config) {
  if (!source) return hal::make_error(hal::ErrorCode::kConfig, "odometry feed: no source");
  auto history = make_history(config);
  if (!history) return tl::unexpected(history.error());
  std::unique_ptr<OdometryFeed> feed(new OdometryFeed(std::move(*history), config));
  feed->source_ = std::move(source);
  feed->thread_ = std::thread([f = feed.get()] { f->run_source(); });
  return feed;
}

hal::Result<std::unique_ptr<OdometryFeed>> OdometryFeed::subscribe(
    const drivers::dds::Participant& participant, const drivers::dds::OdometrySubscriberConfig& dds,
    const FeedConfig& config) {
  auto history = make_history(config);
  if (!history) return tl::unexpected(history.error());
  std::unique_ptr<OdometryFeed> feed(new OdometryFeed(std::move(*history), config));
  feed->find_stamp_jumps_ = false;
  OdometryFeed* f = feed.get();
  drivers::dds::OdometryHandlers handlers{
      [f](const hal::OdometrySample& sample, const drivers::dds::OdometryReception& reception) {
        f->write(sample, reception.written);
      },
      [f](const drivers::dds::StreamGap& gap) { f->on_dds_gap(gap); },
      [f](const hal::Error& error) {
        std::scoped_lock lock(f->mutex_);
        ++f->statistics_.rejected;
        if (f->statistics_.rejected == 1) spdlog::warn("odometry over DDS: {}", error.message);
      }};
  auto subscriber = drivers::dds::OdometrySubscriber::create(participant, dds, std::move(handlers));
  if (!subscriber) return tl::unexpected(subscriber.error());
  feed->subscriber_ = std::move(*subscriber);
  return feed;
}

OdometryFeed::~OdometryFeed() {
  stop();
}

void OdometryFeed::stop() {
  stop_.store(true);
  subscriber_.reset();
  if (thread_.joinable()) thread_.join();
  pushed_.notify_all();
}

void OdometryFeed::run_source() {
  detail::pump(
      *source_, stop_, "odometry source",
      [this](const hal::OdometrySample& sample) {
        write(sample, std::nullopt);
        clock_.note(source_->time_health({}));
      },
      [this](detail::PumpEvent event) {
        if (event == detail::PumpEvent::kRejected) clock_.note(source_->time_health({}));
        if (event == detail::PumpEvent::kEnded) {
          finish();
          return;
        }
        std::scoped_lock lock(mutex_);
        if (event == detail::PumpEvent::kRejected) {
          ++statistics_.rejected;
          return;
        }
        ++statistics_.source_errors;
        if (event == detail::PumpEvent::kDisconnected && last_stamp_)
          add_gap({*last_stamp_, std::nullopt, host_now(), std::nullopt, "disconnected"});
      });
}

void OdometryFeed::finish() {
  {
    std::scoped_lock lock(mutex_);
    statistics_.finished = true;
  }
  pushed_.notify_all();
}

void OdometryFeed::add_gap(FeedGap gap) {
  if (gaps_.size() == kMaxGapsKept) gaps_.erase(gaps_.begin());
  gaps_.push_back(gap);
  ++statistics_.gaps;
}

bool OdometryFeed::gap_open() const {
  return !gaps_.empty() && !gaps_.back().first_after;
}

void OdometryFeed::on_dds_gap(const drivers::dds::StreamGap& gap) {
  std::scoped_lock lock(mutex_);
  statistics_.lost_samples += gap.lost_samples;
  const bool open_before = gap_open();
  if (gap.open) {
    if (!open_before)
      add_gap({gap.last_before, std::nullopt, gap.detected_at, std::nullopt, to_string(gap.cause)});
    return;
  }
  if (open_before) {
    // The silence ends; what ended it names the gap (a restarted node is kWriterChanged).
    gaps_.back().first_after = gap.first_after;
    gaps_.back().cause = to_string(gap.cause);
    return;
  }
  add_gap({gap.last_before, gap.first_after, gap.detected_at, std::nullopt, to_string(gap.cause)});
}

void OdometryFeed::write(const hal::OdometrySample& sample, std::optional<hal::SystemTime> written) {
  const hal::HostTime now = host_now();
  if (!sample.stamps.system) {
    std::scoped_lock lock(mutex_);
    ++statistics_.rejected;
    return;
  }
  const hal::SystemTime stamp = *sample.stamps.system;
  if (auto pushed = history_->push(sample); !pushed) {
    std::scoped_lock lock(mutex_);
    if (statistics_.rejected++ == 0) spdlog::warn("odometry history: {}", pushed.error().message);
    // The clock stepped back: until the stamps pass the newest kept one, every time in between names two
    // moments, the history's and the stream's, and no prior may be built there.
    if (!gap_open() && last_stamp_ && stamp.ns < last_stamp_->ns) {
      spdlog::warn("odometry: the stamps went back by {} ms; no prior until they pass the newest kept one",
                   (last_stamp_->ns - stamp.ns) / 1'000'000);
      add_gap({stamp, std::nullopt, now, std::nullopt, "stamp went back"});
    }
    return;
  }
  const hal::HostTime in_history = config_.observer ? host_now() : now;
  {
    std::scoped_lock lock(mutex_);
    if (gap_open()) {
      gaps_.back().first_after = stamp;
    } else if (find_stamp_jumps_ && last_stamp_ && stamp.ns - last_stamp_->ns > config_.history.max_gap_ns) {
      add_gap({*last_stamp_, stamp, now, std::nullopt, "stamp jump"});
    }
    if (!gaps_.empty() && gaps_.back().first_after && gaps_.back().first_after->ns == stamp.ns)
      gaps_.back().resumed_at = now;
    last_stamp_ = stamp;
    ++statistics_.samples;
    last_arrival_ = now;
  }
  pushed_.notify_all();
  if (config_.observer) config_.observer({sample, in_history, written});
}

FeedStatistics OdometryFeed::statistics() const {
  std::scoped_lock lock(mutex_);
  return statistics_;
}

FeedHealth OdometryFeed::health(hal::HostTime now) const {
  std::scoped_lock lock(mutex_);
  FeedHealth health;
  if (!gaps_.empty()) health.last_gap = gaps_.back();
  if (statistics_.finished) {
    health.state = FeedState::kEnded;
    health.since_last_sample_ns = now.ns - (statistics_.samples > 0 ? last_arrival_ : started_).ns;
    return health;
  }
  if (statistics_.samples == 0) {
    health.state = FeedState::kWaiting;
    health.since_last_sample_ns = now.ns - started_.ns;
    return health;
  }
  health.since_last_sample_ns = now.ns - last_arrival_.ns;
  const bool open_gap = health.last_gap && !health.last_gap->first_after;
  if (open_gap || health.since_last_sample_ns > config_.silent_after_ns) {
    health.state = FeedState::kSilent;
  } else if (health.last_gap && health.last_gap->resumed_at &&
             now.ns - health.last_gap->resumed_at->ns < config_.gap_flag_hold_ns) {
    health.state = FeedState::kGap;
  } else {
    health.state = FeedState::kOk;
  }
  return health;
}

std::optional<FeedGap> OdometryFeed::gap_between(hal::SystemTime from, hal::SystemTime to) const {
  std::scoped_lock lock(mutex_);
  for (const FeedGap& gap : gaps_) {
    const bool before_to = gap.last_before.ns < to.ns;
    const bool after_from = !gap.first_after || gap.first_after->ns > from.ns;
    if (before_to && after_from) return gap;
  }
  return std::nullopt;
}

bool OdometryFeed::wait_for(hal::SystemTime t, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  pushed_.wait_for(lock, timeout,
                   [&] { return detail::covers(*history_, t) || statistics_.finished || stop_.load(); });
  return detail::covers(*history_, t);
}

}  // namespace ravon::odometry_input
