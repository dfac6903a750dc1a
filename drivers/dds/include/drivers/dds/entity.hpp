#pragma once
// RAII ownership of Cyclone DDS entities (participant, topic, writer, reader, waitset, guard condition):
// the handle is dds_delete'd on destruction, which also deletes the entity's children.
#include <dds/dds.h>

#include <string_view>
#include <utility>

#include "hal/result.hpp"

namespace ravon::drivers::dds {

class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept;
  ~Entity() { reset(); }

  dds_entity_t get() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }
  void reset();

 private:
  dds_entity_t handle_ = 0;
};

// An entity from a dds_create_* return value, or the error Cyclone gave, named by `what`.
hal::Result<Entity> adopt(dds_entity_t handle_or_error, std::string_view what);
// Success, or the error Cyclone gave for `what`.
hal::Status check(dds_return_t return_code, std::string_view what);

}  // namespace ravon::drivers::dds
