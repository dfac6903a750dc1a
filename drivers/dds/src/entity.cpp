#include "drivers/dds/entity.hpp"

#include <string>
#include <thread>

#include "drivers/dds/topic.hpp"

namespace ravon::drivers::dds {

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    reset();
    handle_ = std::exchange(other.handle_, 0);
  }
  return *this;
}

void Entity::reset() {
  // A child whose parent went first is already gone; dds_delete then reports a bad handle, harmlessly.
  if (handle_ > 0) dds_delete(handle_);
  handle_ = 0;
}

namespace {

hal::Error dds_error(dds_return_t code, std::string_view what) {
  const hal::ErrorCode kind = code == DDS_RETCODE_TIMEOUT ? hal::ErrorCode::kTimeout : hal::ErrorCode::kIo;
  return hal::Error{kind, std::string(what) + ": " + dds_strretcode(code)};
}

}  // namespace

hal::Result<Entity> adopt(dds_entity_t handle_or_error, std::string_view what) {
  if (handle_or_error < 0) return tl::unexpected(dds_error(handle_or_error, what));
  return Entity(handle_or_error);
}

hal::Status check(dds_return_t return_code, std::string_view what) {
  if (return_code < 0) return tl::unexpected(dds_error(return_code, what));
  return {};
}

namespace {

hal::Result<std::uint32_t> current_matches(dds_entity_t entity, std::uint32_t status) {
  if (status == DDS_PUBLICATION_MATCHED_STATUS) {
    dds_publication_matched_status_t matched{};
    if (auto ok = check(dds_get_publication_matched_status(entity, &matched), "publication matched status");
        !ok)
      return tl::unexpected(ok.error());
    return matched.current_count;
  }
  dds_subscription_matched_status_t matched{};
  if (auto ok = check(dds_get_subscription_matched_status(entity, &matched), "subscription matched status");
      !ok)
    return tl::unexpected(ok.error());
  return matched.current_count;
}

}  // namespace

hal::Status wait_for_match(dds_entity_t entity, std::uint32_t status, std::uint32_t count,
                           std::chrono::nanoseconds timeout, std::string_view what) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    auto matches = current_matches(entity, status);
    if (!matches) return tl::unexpected(matches.error());
    if (*matches >= count) return {};
    if (std::chrono::steady_clock::now() >= deadline)
      return hal::make_error(hal::ErrorCode::kTimeout, std::string(what) + ": " + std::to_string(*matches) +
                                                           " of " + std::to_string(count) +
                                                           " after the timeout");
    // Discovery on a LAN takes milliseconds; polling at 1 ms costs nothing worth a waitset here.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

std::uint32_t matched_readers(dds_entity_t writer) {
  return current_matches(writer, DDS_PUBLICATION_MATCHED_STATUS).value_or(0);
}

}  // namespace ravon::drivers::dds
