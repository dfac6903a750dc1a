// Writes the governance and permissions documents.
#include "documents.hpp"

#include <cstdio>

#include "drivers/dds/keystore/permissions_xml.hpp"
#include "time_format.hpp"

namespace ravon::drivers::dds::keystore {

namespace {

constexpr std::string_view kSchemaBase = "http://www.omg.org/spec/DDS-SECURITY/20170901/";

std::string root_open(std::string_view schema) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" xsi:noNamespaceSchemaLocation=\"" +
         std::string(kSchemaBase) + std::string(schema) + "\">\n";
}

// Text and attribute values alike; the control characters an attribute would lose to whitespace
// normalisation (and a CR, which any text loses) become character references.
std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\t':
        out += "&#9;";
        break;
      case '\n':
        out += "&#10;";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

const char* kind(Protection protection) {
  switch (protection) {
    case Protection::kNone:
      return "NONE";
    case Protection::kSign:
      return "SIGN";
    case Protection::kEncrypt:
      return "ENCRYPT";
  }
  return "ENCRYPT";
}

void append_topics(std::string& xml, const char* element, const std::vector<std::string>& topics) {
  if (topics.empty()) return;
  xml += "        <" + std::string(element) + ">\n          <topics>\n";
  for (const std::string& topic : topics) xml += "            <topic>" + escape(topic) + "</topic>\n";
  xml += "          </topics>\n        </" + std::string(element) + ">\n";
}

}  // namespace

std::string governance_xml(Protection protection) {
  const std::string k = kind(protection);
  return root_open("omg_shared_ca_governance.xsd") +
         "  <domain_access_rules>\n"
         "    <domain_rule>\n"
         "      <domains>\n"
         "        <id_range>\n"
         "          <min>0</min>\n"
         "          <max>" +
         std::to_string(kMaxDomainId) +
         "</max>\n"
         "        </id_range>\n"
         "      </domains>\n"
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>" +
         k +
         "</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>" +
         k +
         "</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>" +
         k +
         "</rtps_protection_kind>\n"
         "      <topic_access_rules>\n"
         "        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>" +
         k +
         "</metadata_protection_kind>\n"
         "          <data_protection_kind>" +
         k +
         "</data_protection_kind>\n"
         "        </topic_rule>\n"
         "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
}

std::string permissions_xml(const std::vector<PermissionsGrant>& grants) {
  std::string xml = root_open("omg_shared_ca_permissions.xsd") + "  <permissions>\n";
  for (const PermissionsGrant& grant : grants) {
    xml += "    <grant name=\"" + escape(grant.name) + "\">\n";
    xml += "      <subject_name>" + escape(grant.subject_name) + "</subject_name>\n";
    xml += "      <validity>\n";
    xml += "        <not_before>" + xml_time(grant.not_before) + "</not_before>\n";
    xml += "        <not_after>" + xml_time(grant.not_after) + "</not_after>\n";
    xml += "      </validity>\n";
    if (!grant.publish.empty() || !grant.subscribe.empty()) {
      xml += "      <allow_rule>\n";
      xml += "        <domains>\n          <id_range>\n            <min>0</min>\n            <max>" +
             std::to_string(kMaxDomainId) + "</max>\n          </id_range>\n        </domains>\n";
      append_topics(xml, "publish", grant.publish);
      append_topics(xml, "subscribe", grant.subscribe);
      xml += "      </allow_rule>\n";
    }
    xml += "      <default>" + escape(grant.default_rule) + "</default>\n";
    xml += "    </grant>\n";
  }
  xml += "  </permissions>\n</dds>\n";
  return xml;
}

}  // namespace ravon::drivers::dds::keystore
