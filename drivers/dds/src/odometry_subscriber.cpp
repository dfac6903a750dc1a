#include "drivers/dds/odometry_subscriber.hpp"

#include <algorithm>
#include <cmath>

#include "drivers/dds/host_clock.hpp"
#include "drivers/dds/odometry_conversion.hpp"

namespace ravon::drivers::dds {

namespace {

// How often the thread wakes without data, to notice a silence: a quarter of the limit it checks.
std::int64_t idle_wait_ns(const StreamGapConfig& gaps) {
  return std::max<std::int64_t>(gaps.silence_limit_ns / 4, 1'000'000);
}

}  // namespace

hal::Result<std::unique_ptr<OdometrySubscriber>> OdometrySubscriber::create(
    const Participant& participant, const OdometrySubscriberConfig& config, OdometryHandlers handlers) {
  if (auto valid = validate(config.gaps); !valid) return tl::unexpected(valid.error());
  if (!handlers.on_sample || !handlers.on_gap || !handlers.on_error)
    return hal::make_error(hal::ErrorCode::kConfig,
                           "OdometrySubscriber needs on_sample, on_gap and on_error");
  auto name = dds_topic_name(config.topic);
  if (!name) return tl::unexpected(name.error());
  auto topic = Topic<OdometryMsg>::create(participant, *name);
  if (!topic) return tl::unexpected(topic.error());
  auto reader = Reader<OdometryMsg>::create(participant, *topic, QosProfile::kStream);
  if (!reader) return tl::unexpected(reader.error());
  if (auto masked =
          check(dds_set_status_mask(reader->get(), DDS_DATA_AVAILABLE_STATUS | DDS_SAMPLE_LOST_STATUS),
                "dds_set_status_mask");
      !masked)
    return tl::unexpected(masked.error());

  auto waitset = adopt(dds_create_waitset(participant.get()), "dds_create_waitset");
  if (!waitset) return tl::unexpected(waitset.error());
  auto wake = adopt(dds_create_guardcondition(participant.get()), "dds_create_guardcondition");
  if (!wake) return tl::unexpected(wake.error());
  if (auto attached =
          check(dds_waitset_attach(waitset->get(), reader->get(), reader->get()), "attach reader");
      !attached)
    return tl::unexpected(attached.error());
  if (auto attached = check(dds_waitset_attach(waitset->get(), wake->get(), wake->get()), "attach guard");
      !attached)
    return tl::unexpected(attached.error());

  return std::unique_ptr<OdometrySubscriber>(new OdometrySubscriber(std::move(*topic), std::move(*reader),
                                                                    std::move(*waitset), std::move(*wake),
                                                                    config, std::move(handlers)));
}

OdometrySubscriber::OdometrySubscriber(Topic<OdometryMsg> topic, Reader<OdometryMsg> reader, Entity waitset,
                                       Entity wake, const OdometrySubscriberConfig& config,
                                       OdometryHandlers handlers)
    : topic_(std::move(topic)),
      reader_(std::move(reader)),
      waitset_(std::move(waitset)),
      wake_(std::move(wake)),
      handlers_(std::move(handlers)),
      gaps_(config.gaps),
      wait_ns_(idle_wait_ns(config.gaps)),
      thread_([this] { run(); }) {}

OdometrySubscriber::~OdometrySubscriber() {
  stop_.store(true);
  dds_set_guardcondition(wake_.get(), true);
  thread_.join();
}

OdometrySubscriberStatistics OdometrySubscriber::statistics() const {
  return {received_.load(), refused_.load(), gap_count_.load(), lost_samples_.load()};
}

void OdometrySubscriber::run() {
  while (!stop_.load()) {
    const dds_return_t woke = dds_waitset_wait(waitset_.get(), nullptr, 0, wait_ns_);
    if (stop_.load()) break;
    if (woke < 0) {
      handlers_.on_error(check(woke, "dds_waitset_wait").error());
      continue;
    }
    dds_sample_lost_status_t lost{};
    if (dds_get_sample_lost_status(reader_.get(), &lost) == DDS_RETCODE_OK && lost.total_count_change > 0) {
      lost_samples_ += static_cast<std::uint64_t>(lost.total_count_change);
      gaps_.on_samples_lost(static_cast<std::uint32_t>(lost.total_count_change));
    }
    take_available();
    if (auto gap = gaps_.on_idle(host_now())) {
      ++gap_count_;
      handlers_.on_gap(*gap);
    }
  }
}

void OdometrySubscriber::take_available() {
  auto taken = reader_.take(
      [this](const OdometryMsg& message, const dds_sample_info_t& info) { receive(message, info); });
  if (!taken) handlers_.on_error(taken.error());
}

void OdometrySubscriber::receive(const OdometryMsg& message, const dds_sample_info_t& info) {
  const hal::HostTime received = host_now();
  auto sample = from_ros_odometry(message, received);
  if (!sample) {
    ++refused_;
    handlers_.on_error(sample.error());
    return;
  }
  const auto gap = gaps_.on_sample(*sample->stamps.system, received, info.publication_handle);
  const bool same_stream = previous_ && !(gap && gap->cause == GapCause::kWriterChanged);
  sample->sequence = static_cast<std::uint32_t>(received_.load());
  sample->distance_m = same_stream ? previous_->distance_m + std::hypot(sample->pose.x - previous_->pose.x,
                                                                        sample->pose.y - previous_->pose.y)
                                   : 0.0;
  previous_ = *sample;
  ++received_;
  if (gap) {
    ++gap_count_;
    handlers_.on_gap(*gap);
  }
  handlers_.on_sample(*sample, OdometryReception{received, hal::SystemTime{info.source_timestamp}});
}

}  // namespace ravon::drivers::dds
