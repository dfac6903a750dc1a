#include "odometry_input/head_feed.hpp"

#include <algorithm>

#include "source_pump.hpp"

namespace ravon::odometry_input {

HeadFeedConfig head_feed_config_of(std::size_t finite_samples) {
  HeadFeedConfig config;
  config.history.capacity = std::max(config.history.capacity, finite_samples + 1);
  return config;
}

HeadFeed::HeadFeed(std::unique_ptr<timesync::HeadPoseHistory> history, std::unique_ptr<HeadSource> source)
    : history_(std::move(history)), source_(std::move(source)) {}

hal::Result<std::unique_ptr<HeadFeed>> HeadFeed::start(std::unique_ptr<HeadSource> source,
                                                       const HeadFeedConfig& config) {
  if (!source) return hal::make_error(hal::ErrorCode::kConfig, "head feed: no source");
  auto history = timesync::HeadPoseHistory::create(config.history);
  if (!history) return tl::unexpected(history.error());
  std::unique_ptr<HeadFeed> feed(new HeadFeed(std::move(*history), std::move(source)));
  feed->thread_ = std::thread([f = feed.get()] { f->run(); });
  return feed;
}

HeadFeed::~HeadFeed() {
  stop();
}

void HeadFeed::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  pushed_.notify_all();
}

void HeadFeed::run() {
  detail::pump(
      *source_, stop_, "pan/tilt unit",
      [this](const hal::HeadJointSample& sample) {
        write(sample);
        clock_.note(source_->time_health({}));
      },
      [this](detail::PumpEvent event) {
        if (event == detail::PumpEvent::kRejected) clock_.note(source_->time_health({}));
        {
          std::scoped_lock lock(mutex_);
          switch (event) {
            case detail::PumpEvent::kRejected:
              ++statistics_.rejected;
              break;
            case detail::PumpEvent::kDisconnected:
            case detail::PumpEvent::kFailed:
              ++statistics_.source_errors;
              break;
            case detail::PumpEvent::kEnded:
              statistics_.finished = true;
              break;
          }
        }
        if (event == detail::PumpEvent::kEnded) pushed_.notify_all();
      });
}

void HeadFeed::write(const hal::HeadJointSample& sample) {
  const hal::Status pushed = history_->push(sample);
  {
    std::scoped_lock lock(mutex_);
    if (!pushed) {
      if (statistics_.rejected++ == 0) spdlog::warn("head pose history: {}", pushed.error().message);
      return;
    }
    ++statistics_.samples;
  }
  pushed_.notify_all();
}

HeadFeedStatistics HeadFeed::statistics() const {
  std::scoped_lock lock(mutex_);
  return statistics_;
}

bool HeadFeed::wait_for(hal::SystemTime t, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  pushed_.wait_for(lock, timeout,
                   [&] { return detail::covers(*history_, t) || statistics_.finished || stop_.load(); });
  return detail::covers(*history_, t);
}

}  // namespace ravon::odometry_input
