#pragma once
// A domain participant. Cyclone reads its configuration (CYCLONEDDS_URI) when the first participant of a
// domain is created in the process: set the variable before that (drivers/dds/config/loopback.xml for tests).
#include "drivers/dds/entity.hpp"

namespace ravon::drivers::dds {

class Participant {
 public:
  static hal::Result<Participant> create(dds_domainid_t domain = DDS_DOMAIN_DEFAULT);
  dds_entity_t get() const { return entity_.get(); }

 private:
  explicit Participant(Entity entity) : entity_(std::move(entity)) {}
  Entity entity_;
};

}  // namespace ravon::drivers::dds
