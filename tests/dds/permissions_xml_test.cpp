// The permissions document: what permissions_xml writes, read_permissions_xml reads back; what it refuses.
#include "drivers/dds/keystore/permissions_xml.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace ks = ravon::drivers::dds::keystore;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

namespace {

ks::PermissionsGrant sample_grant() {
  ks::PermissionsGrant grant;
  grant.name = "/ravon/vo";
  grant.subject_name = "CN=/ravon/vo";
  grant.not_before = std::chrono::sys_days{std::chrono::year{2026} / 12 / 19} + std::chrono::hours{12};
  grant.not_after = grant.not_before + std::chrono::days{365};
  grant.publish = {"rt/vo/*", "rt/tf"};
  grant.subscribe = {"rt/odom"};
  return grant;
}

std::string refusal(const std::string& xml) {
  auto read = ks::read_permissions_xml(xml, "/keystore/permissions.xml");
  EXPECT_FALSE(read) << xml;
  return read ? std::string() : read.error().message;
}

TEST(PermissionsXmlTest, WritesTheSchemasLayout) {
  const std::string xml = ks::permissions_xml({sample_grant()});
  EXPECT_THAT(xml, HasSubstr("omg_shared_ca_permissions.xsd"));
  EXPECT_THAT(xml, HasSubstr("<grant name=\"/ravon/vo\">"));
  EXPECT_THAT(xml, HasSubstr("<not_before>2026-12-19T12:00:00</not_before>"));
  EXPECT_THAT(xml, HasSubstr("<not_after>2027-12-19T12:00:00</not_after>"));
  EXPECT_THAT(xml, HasSubstr("<topic>rt/vo/*</topic>"));
  EXPECT_THAT(xml, HasSubstr("<default>DENY</default>"));
}

TEST(PermissionsXmlTest, OmitsAnEmptyPublishOrSubscribe) {
  ks::PermissionsGrant grant = sample_grant();
  grant.subscribe.clear();
  const std::string xml = ks::permissions_xml({grant});
  EXPECT_THAT(xml, HasSubstr("<publish>"));
  EXPECT_THAT(xml, Not(HasSubstr("<subscribe>")));
}

TEST(PermissionsXmlTest, ReadsBackWhatItWrites) {
  ks::PermissionsGrant odd = sample_grant();
  odd.name = "a&b <\"c\">\t'd'";
  odd.subject_name = "CN=x&y<z>";
  odd.publish = {"rt/a&b"};
  const std::vector<ks::PermissionsGrant> grants = {sample_grant(), odd};
  const std::string xml = ks::permissions_xml(grants);
  EXPECT_THAT(xml, HasSubstr("CN=x&amp;y&lt;z&gt;"));
  auto read = ks::read_permissions_xml(xml, "permissions.xml");
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_EQ(*read, grants);
}

TEST(PermissionsXmlTest, RefusesMalformedXmlWithTheSource) {
  const std::string xml = ks::permissions_xml({sample_grant()});
  const std::string error = refusal(xml.substr(0, xml.size() / 2));
  EXPECT_THAT(error, StartsWith("/keystore/permissions.xml: line "));
}

TEST(PermissionsXmlTest, RefusesADtdAndLeavesEntitiesUnexpanded) {
  const std::string error = refusal(
      "<?xml version=\"1.0\"?><!DOCTYPE dds [<!ENTITY x \"CN=/ravon/vo\">]><dds><permissions><grant "
      "name=\"g\">"
      "<subject_name>&x;</subject_name></grant></permissions></dds>");
  EXPECT_THAT(error, HasSubstr("a DTD is not allowed"));
}

TEST(PermissionsXmlTest, RefusesMissingOrRepeatedElements) {
  EXPECT_THAT(refusal("<dds><permissions/></dds>"), HasSubstr("<permissions> has no <grant>"));
  EXPECT_THAT(refusal("<other/>"), HasSubstr("the root element is not <dds>"));
  EXPECT_THAT(
      refusal("<dds><permissions><grant name=\"g\"><validity/><default>DENY</default></grant></permissions>"
              "</dds>"),
      HasSubstr("<grant> has no <subject_name>"));
  EXPECT_THAT(
      refusal("<dds><permissions><grant name=\"g\"><subject_name>CN=a</subject_name><subject_name>CN=b"
              "</subject_name></grant></permissions></dds>"),
      HasSubstr("more than one <subject_name>"));
  EXPECT_THAT(
      refusal("<dds><permissions><grant><subject_name>CN=a</subject_name></grant></permissions></dds>"),
      HasSubstr("no name attribute"));
}

TEST(PermissionsXmlTest, RefusesABadTimeOrDefaultOrADenyRule) {
  std::string xml = ks::permissions_xml({sample_grant()});
  std::string bad_time = xml;
  bad_time.replace(bad_time.find("2027-12-19T12:00:00"), 19, "2027-02-30T12:00:00");
  EXPECT_THAT(refusal(bad_time), HasSubstr("<not_after> '2027-02-30T12:00:00' is not a time"));
  std::string far = xml;
  far.replace(far.find("2027-12-19T12:00:00"), 19, "9999-12-31T23:59:59");
  EXPECT_THAT(refusal(far), HasSubstr("is not a time"));
  std::string bad_default = xml;
  bad_default.replace(bad_default.find("DENY"), 4, "MAYBE");
  EXPECT_THAT(refusal(bad_default), HasSubstr("<default> must be DENY or ALLOW"));
  std::string deny = xml;
  deny.replace(deny.find("<allow_rule>"), 12, "<deny_rule>");
  deny.replace(deny.find("</allow_rule>"), 13, "</deny_rule>");
  EXPECT_THAT(refusal(deny), HasSubstr("<deny_rule>"));
}

}  // namespace
