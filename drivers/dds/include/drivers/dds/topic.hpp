#pragma once
// A typed topic, writer and reader over Cyclone's C API, each owning its entity.
#include <array>
#include <chrono>
#include <cstdint>
#include <string>

#include "drivers/dds/entity.hpp"
#include "drivers/dds/message_types.hpp"
#include "drivers/dds/participant.hpp"
#include "drivers/dds/qos.hpp"

namespace ravon::drivers::dds {

template <TopicMessage Message>
class Topic {
 public:
  // `dds_name` is the DDS topic name ("rt/odom"; see dds_topic_name).
  static hal::Result<Topic> create(const Participant& participant, const std::string& dds_name) {
    auto entity = adopt(dds_create_topic(participant.get(), MessageDescriptor<Message>::value,
                                         dds_name.c_str(), nullptr, nullptr),
                        "dds_create_topic " + dds_name);
    if (!entity) return tl::unexpected(entity.error());
    return Topic(std::move(*entity), dds_name);
  }
  dds_entity_t get() const { return entity_.get(); }
  const std::string& name() const { return name_; }

 private:
  Topic(Entity entity, std::string name) : entity_(std::move(entity)), name_(std::move(name)) {}
  Entity entity_;
  std::string name_;
};

// Waits until `entity` (a writer or reader) matches at least `count` peers; kTimeout when it does not.
hal::Status wait_for_match(dds_entity_t entity, std::uint32_t status, std::uint32_t count,
                           std::chrono::nanoseconds timeout, std::string_view what);
std::uint32_t matched_readers(dds_entity_t writer);

template <TopicMessage Message>
class Writer {
 public:
  static hal::Result<Writer> create(const Participant& participant, const Topic<Message>& topic,
                                    QosProfile profile) {
    const QosPtr qos = make_qos(profile);
    auto entity = adopt(dds_create_writer(participant.get(), topic.get(), qos.get(), nullptr),
                        "dds_create_writer " + topic.name());
    if (!entity) return tl::unexpected(entity.error());
    return Writer(std::move(*entity));
  }

  hal::Status write(const Message& message) { return check(dds_write(entity_.get(), &message), "dds_write"); }
  // A writer that does not wait for its reader loses what it writes before discovery matched them.
  hal::Status wait_for_readers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return wait_for_match(entity_.get(), DDS_PUBLICATION_MATCHED_STATUS, count, timeout, "matched readers");
  }
  std::uint32_t matched() const { return matched_readers(entity_.get()); }
  dds_entity_t get() const { return entity_.get(); }

 private:
  explicit Writer(Entity entity) : entity_(std::move(entity)) {}
  Entity entity_;
};

template <TopicMessage Message>
class Reader {
 public:
  static constexpr int kTakeBatch = 16;

  static hal::Result<Reader> create(const Participant& participant, const Topic<Message>& topic,
                                    QosProfile profile) {
    const QosPtr qos = make_qos(profile);
    auto entity = adopt(dds_create_reader(participant.get(), topic.get(), qos.get(), nullptr),
                        "dds_create_reader " + topic.name());
    if (!entity) return tl::unexpected(entity.error());
    return Reader(std::move(*entity));
  }

  // Takes everything the reader holds, oldest first, calling on_sample(const Message&, const
  // dds_sample_info_t&) for each valid sample. The samples are loaned from Cyclone (no copy) and returned
  // before this returns.
  template <typename OnSample>
  hal::Result<std::size_t> take(OnSample&& on_sample) {
    std::size_t taken = 0;
    for (;;) {
      std::array<void*, kTakeBatch> samples{};
      std::array<dds_sample_info_t, kTakeBatch> infos{};
      const dds_return_t n = dds_take(entity_.get(), samples.data(), infos.data(), kTakeBatch, kTakeBatch);
      if (n < 0) return tl::unexpected(check(n, "dds_take").error());
      const auto count = static_cast<std::size_t>(n);
      for (std::size_t i = 0; i < count; ++i) {
        if (infos[i].valid_data) {
          on_sample(*static_cast<const Message*>(samples[i]), infos[i]);
          ++taken;
        }
      }
      if (n > 0) {
        if (auto returned = check(dds_return_loan(entity_.get(), samples.data(), n), "dds_return_loan");
            !returned)
          return tl::unexpected(returned.error());
      }
      if (n < kTakeBatch) return taken;
    }
  }
  hal::Status wait_for_writers(std::uint32_t count, std::chrono::nanoseconds timeout) const {
    return wait_for_match(entity_.get(), DDS_SUBSCRIPTION_MATCHED_STATUS, count, timeout, "matched writers");
  }
  dds_entity_t get() const { return entity_.get(); }

 private:
  explicit Reader(Entity entity) : entity_(std::move(entity)) {}
  Entity entity_;
};

}  // namespace ravon::drivers::dds
