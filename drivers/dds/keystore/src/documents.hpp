#pragma once
// The governance document (omg_shared_ca_governance.xsd) as SROS2 writes it; the permissions document is
// in permissions_xml.hpp.
#include <string>

#include "drivers/dds/keystore/keystore.hpp"

namespace ravon::drivers::dds::keystore {

// Cyclone DDS 0.10.2 refuses a governance or permissions document naming a domain id above 230 ("Can not
// parse governance file"), the largest its default port mapping allows.
inline constexpr int kMaxDomainId = 230;

std::string governance_xml(Protection protection);

}  // namespace ravon::drivers::dds::keystore
