// The keystore: what create_keystore and create_enclave write, and each refusal of open_enclave.
#include "drivers/dds/keystore/keystore.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/dds/keystore/permissions_xml.hpp"
#include "keystore_test_support.hpp"

namespace ks = ravon::drivers::dds::keystore;
namespace fs = std::filesystem;
using ravon::keystore_testing::read_text;
using ravon::keystore_testing::replace_in_file;
using ravon::keystore_testing::TempFolder;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

namespace {

using namespace std::chrono_literals;

class KeystoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ks::create_keystore(root_)) << "create_keystore";
    ASSERT_TRUE(ks::create_enclave(root_, "/ravon/vo", {.grants = ks::vo_grants()}));
    ASSERT_TRUE(ks::create_enclave(root_, "/ravon/odom_node", {.grants = ks::odom_node_grants()}));
  }

  fs::path enclave(const std::string& name) const { return root_ / "enclaves" / name.substr(1); }

  // open_enclave's error for `name`, or a failure where it succeeds.
  std::string refusal(const std::string& name) const {
    auto opened = ks::open_enclave(root_, name);
    EXPECT_FALSE(opened) << name << " opened";
    if (opened) return {};
    EXPECT_EQ(opened.error().code, ravon::hal::ErrorCode::kConfig);
    return opened.error().message;
  }

  TempFolder dir_;
  fs::path root_ = dir_.path() / "keystore";
};

fs::perms mode(const fs::path& path) {
  return fs::status(path).permissions() & fs::perms::all;
}

TEST_F(KeystoreTest, CreatesTheLayoutAndOpensEachEnclave) {
  for (const char* file :
       {"public/identity_ca.cert.pem", "public/permissions_ca.cert.pem", "private/identity_ca.key.pem",
        "private/permissions_ca.key.pem", "enclaves/governance.xml", "enclaves/governance.p7s",
        "enclaves/ravon/vo/permissions.xml"})
    EXPECT_TRUE(fs::is_regular_file(root_ / file)) << file;
  for (const std::string name : {"/ravon/vo", "/ravon/odom_node"}) {
    auto files = ks::open_enclave(root_, name);
    ASSERT_TRUE(files) << files.error().message;
    for (const fs::path& file : {files->identity_ca, files->certificate, files->private_key,
                                 files->permissions_ca, files->governance, files->permissions}) {
      EXPECT_TRUE(fs::is_regular_file(file)) << file;
      EXPECT_THAT(file.string(), StartsWith(enclave(name).string())) << file;
    }
  }
}

TEST_F(KeystoreTest, PrivateKeysAreReadableByTheOwnerOnly) {
  const auto owner_read_write = fs::perms::owner_read | fs::perms::owner_write;
  for (const fs::path& key : {root_ / "private/identity_ca.key.pem", root_ / "private/permissions_ca.key.pem",
                              enclave("/ravon/vo") / "key.pem", enclave("/ravon/odom_node") / "key.pem"})
    EXPECT_EQ(mode(key), owner_read_write) << key;
  EXPECT_EQ(mode(root_ / "public/identity_ca.cert.pem") & fs::perms::others_write, fs::perms::none);
}

TEST_F(KeystoreTest, WritesTheGovernanceAndPermissionsDocuments) {
  const std::string governance = read_text(root_ / "enclaves/governance.xml");
  EXPECT_THAT(governance, HasSubstr("<min>0</min>"));
  EXPECT_THAT(governance, HasSubstr("<max>230</max>"));
  EXPECT_THAT(governance, HasSubstr("<rtps_protection_kind>ENCRYPT</rtps_protection_kind>"));
  EXPECT_THAT(governance, HasSubstr("<data_protection_kind>ENCRYPT</data_protection_kind>"));
  EXPECT_THAT(governance, HasSubstr("<enable_join_access_control>true</enable_join_access_control>"));
  EXPECT_THAT(governance, HasSubstr("omg_shared_ca_governance.xsd"));

  auto grants =
      ks::read_permissions_xml(read_text(enclave("/ravon/vo") / "permissions.xml"), "permissions.xml");
  ASSERT_TRUE(grants) << grants.error().message;
  ASSERT_EQ(grants->size(), 1u);
  const ks::PermissionsGrant& grant = grants->front();
  EXPECT_EQ(grant.name, "/ravon/vo");
  EXPECT_EQ(grant.subject_name, "CN=/ravon/vo");
  EXPECT_THAT(grant.publish, ElementsAre("rt/vo/*", "rt/tf", "rt/local_map", "rt/time_health"));
  EXPECT_THAT(grant.subscribe, ElementsAre("rt/odom"));
  EXPECT_EQ(grant.default_rule, "DENY");
  EXPECT_EQ(grant.not_after - grant.not_before, std::chrono::days{365});
}

TEST(KeystoreProtectionTest, GovernanceFollowsTheProtection) {
  TempFolder dir;
  ASSERT_TRUE(ks::create_keystore(dir.path() / "keystore", {.protection = ks::Protection::kNone}));
  const std::string governance = read_text(dir.path() / "keystore/enclaves/governance.xml");
  EXPECT_THAT(governance, HasSubstr("<discovery_protection_kind>NONE</discovery_protection_kind>"));
  EXPECT_THAT(governance, HasSubstr("<metadata_protection_kind>NONE</metadata_protection_kind>"));
  EXPECT_THAT(governance, Not(HasSubstr("ENCRYPT")));
}

TEST_F(KeystoreTest, RefusesAnExpiredCertificate) {
  const auto now = std::chrono::system_clock::now();
  ASSERT_TRUE(ks::create_enclave(root_, "/ravon/old",
                                 {.grants = ks::vo_grants(),
                                  .not_before = now - std::chrono::days{3},
                                  .validity = std::chrono::days{1}}));
  const std::string error = refusal("/ravon/old");
  EXPECT_THAT(error, StartsWith((enclave("/ravon/old") / "cert.pem").string() + ": "));
  EXPECT_THAT(error, HasSubstr("the certificate expired on "));
  EXPECT_THAT(error, HasSubstr(" UTC"));
}

TEST_F(KeystoreTest, RefusesACertificateNotYetValid) {
  ASSERT_TRUE(ks::create_enclave(
      root_, "/ravon/later",
      {.grants = ks::vo_grants(), .not_before = std::chrono::system_clock::now() + std::chrono::days{2}}));
  const std::string error = refusal("/ravon/later");
  EXPECT_THAT(error, StartsWith((enclave("/ravon/later") / "cert.pem").string() + ": "));
  EXPECT_THAT(error, HasSubstr("not valid before"));
}

TEST_F(KeystoreTest, RefusesAnIdentityFromAnotherKeystore) {
  const fs::path other = dir_.path() / "other";
  ASSERT_TRUE(ks::create_keystore(other));
  ASSERT_TRUE(ks::create_enclave(other, "/ravon/vo", {.grants = ks::vo_grants()}));
  for (const char* file : {"cert.pem", "key.pem"})
    fs::copy_file(other / "enclaves/ravon/vo" / file, enclave("/ravon/vo") / file,
                  fs::copy_options::overwrite_existing);
  const std::string error = refusal("/ravon/vo");
  EXPECT_THAT(error, StartsWith((enclave("/ravon/vo") / "cert.pem").string() + ": "));
  EXPECT_THAT(error, HasSubstr("not signed by the identity CA"));
}

TEST_F(KeystoreTest, RefusesAnotherKeystoresCaCopiedIn) {
  const fs::path other = dir_.path() / "other";
  ASSERT_TRUE(ks::create_keystore(other));
  fs::copy_file(other / "public/identity_ca.cert.pem", enclave("/ravon/vo") / "identity_ca.cert.pem",
                fs::copy_options::overwrite_existing);
  const std::string error = refusal("/ravon/vo");
  EXPECT_THAT(error, StartsWith((enclave("/ravon/vo") / "identity_ca.cert.pem").string() + ": "));
  EXPECT_THAT(error, HasSubstr("not the keystore's CA certificate"));
}

TEST_F(KeystoreTest, RefusesTamperedPermissions) {
  ASSERT_TRUE(replace_in_file(enclave("/ravon/vo") / "permissions.p7s", "rt/odom", "rt/odon"));
  const std::string error = refusal("/ravon/vo");
  EXPECT_THAT(error, StartsWith((enclave("/ravon/vo") / "permissions.p7s").string() + ": "));
  EXPECT_THAT(error, HasSubstr("tampered"));
}

TEST_F(KeystoreTest, RefusesTamperedGovernance) {
  ASSERT_TRUE(replace_in_file(enclave("/ravon/vo") / "governance.p7s", "<max>230</max>", "<max>229</max>"));
  const std::string error = refusal("/ravon/vo");
  EXPECT_THAT(error, StartsWith((enclave("/ravon/vo") / "governance.p7s").string() + ": "));
  EXPECT_THAT(error, HasSubstr("tampered"));
}

TEST_F(KeystoreTest, RefusesGovernanceSignedByAnotherPermissionsCa) {
  const fs::path other = dir_.path() / "other";
  ASSERT_TRUE(ks::create_keystore(other));
  fs::copy_file(other / "enclaves/governance.p7s", enclave("/ravon/vo") / "governance.p7s",
                fs::copy_options::overwrite_existing);
  const std::string error = refusal("/ravon/vo");
  EXPECT_THAT(error, StartsWith((enclave("/ravon/vo") / "governance.p7s").string() + ": "));
  EXPECT_THAT(error, HasSubstr("not signed by the permissions CA"));
}

TEST_F(KeystoreTest, RefusesUnsignedPermissions) {
  fs::copy_file(enclave("/ravon/vo") / "permissions.xml", enclave("/ravon/vo") / "permissions.p7s",
                fs::copy_options::overwrite_existing);
  const std::string error = refusal("/ravon/vo");
  EXPECT_THAT(error, StartsWith((enclave("/ravon/vo") / "permissions.p7s").string() + ": "));
  EXPECT_THAT(error, HasSubstr("not an S/MIME signed document"));
}

TEST_F(KeystoreTest, RefusesAnotherEnclavesPermissions) {
  fs::copy_file(enclave("/ravon/odom_node") / "permissions.p7s", enclave("/ravon/vo") / "permissions.p7s",
                fs::copy_options::overwrite_existing);
  const std::string error = refusal("/ravon/vo");
  EXPECT_THAT(error, StartsWith((enclave("/ravon/vo") / "permissions.p7s").string() + ": "));
  EXPECT_THAT(error, HasSubstr("subject mismatch"));
  EXPECT_THAT(error, HasSubstr("CN=/ravon/odom_node"));
}

TEST_F(KeystoreTest, RefusesAnotherEnclavesKey) {
  fs::copy_file(enclave("/ravon/odom_node") / "key.pem", enclave("/ravon/vo") / "key.pem",
                fs::copy_options::overwrite_existing);
  const std::string error = refusal("/ravon/vo");
  EXPECT_THAT(error, StartsWith((enclave("/ravon/vo") / "key.pem").string() + ": "));
  EXPECT_THAT(error, HasSubstr("this key is not the certificate's"));
}

TEST_F(KeystoreTest, RefusesAMissingFile) {
  fs::remove(enclave("/ravon/vo") / "governance.p7s");
  EXPECT_EQ(refusal("/ravon/vo"), (enclave("/ravon/vo") / "governance.p7s").string() + ": missing");
  EXPECT_THAT(refusal("/ravon/nothing"), StartsWith(enclave("/ravon/nothing").string() + ": missing"));
}

TEST_F(KeystoreTest, RefusesToCreateOverAnExistingKeystore) {
  auto again = ks::create_keystore(root_);
  ASSERT_FALSE(again);
  EXPECT_THAT(again.error().message, StartsWith(root_.string() + ": "));
  EXPECT_THAT(again.error().message, HasSubstr("a keystore exists here"));

  fs::create_directories(dir_.path() / "not_empty");
  ravon::keystore_testing::write_text(dir_.path() / "not_empty" / "x", "x");
  auto over_files = ks::create_keystore(dir_.path() / "not_empty");
  ASSERT_FALSE(over_files);
  EXPECT_THAT(over_files.error().message, HasSubstr("not an empty folder"));
}

TEST_F(KeystoreTest, RefusesABadEnclaveName) {
  for (const char* name : {"ravon/vo", "/", "/ravon//vo", "/ravon/vo/", "/ravon/v-o", "/ravon/../vo"}) {
    auto created = ks::create_enclave(root_, name, {.grants = ks::vo_grants()});
    ASSERT_FALSE(created) << name;
    EXPECT_THAT(created.error().message, StartsWith(root_.string() + ": ")) << name;
    EXPECT_THAT(created.error().message, HasSubstr("is not of the form /a/b_c")) << name;
    EXPECT_THAT(refusal(name), HasSubstr("is not of the form /a/b_c")) << name;
  }
}

TEST_F(KeystoreTest, RefusesAnEnclaveWithoutGrantsOrWithABadTopic) {
  auto empty = ks::create_enclave(root_, "/ravon/idle", {});
  ASSERT_FALSE(empty);
  EXPECT_THAT(empty.error().message, HasSubstr("at least one grant"));
  auto bad = ks::create_enclave(root_, "/ravon/bad", {.grants = {.publish = {"odom"}, .subscribe = {}}});
  ASSERT_FALSE(bad);
  EXPECT_THAT(bad.error().message, HasSubstr("'odom'"));
  auto bad_wildcard =
      ks::create_enclave(root_, "/ravon/bad", {.grants = {.publish = {"/vo/*/x*"}, .subscribe = {}}});
  ASSERT_FALSE(bad_wildcard);
  EXPECT_FALSE(fs::exists(enclave("/ravon/bad")));
}

TEST_F(KeystoreTest, ReplacesAnEnclave) {
  ASSERT_TRUE(ks::create_enclave(root_, "/ravon/vo", {.grants = {.publish = {"/other"}, .subscribe = {}}}));
  auto listed = ks::list_enclaves(root_);
  ASSERT_TRUE(listed) << listed.error().message;
  ASSERT_EQ(listed->size(), 2u);
  EXPECT_THAT(listed->at(1).grants.publish, ElementsAre("/other"));
  EXPECT_TRUE(listed->at(1).grants.subscribe.empty());
}

TEST_F(KeystoreTest, ListsEachEnclavesGrantsByRos2Names) {
  ASSERT_TRUE(ks::create_enclave(root_, "/tools/viewer",
                                 {.grants = {.publish = {}, .subscribe = {"/vo/odom", "/local_map", "/vo_*"}},
                                  .validity = std::chrono::days{30}}));
  auto listed = ks::list_enclaves(root_);
  ASSERT_TRUE(listed) << listed.error().message;
  ASSERT_EQ(listed->size(), 3u);
  const ks::EnclaveSummary& odom_node = listed->at(0);
  EXPECT_EQ(odom_node.enclave, "/ravon/odom_node");
  EXPECT_EQ(odom_node.subject, "CN=/ravon/odom_node");
  EXPECT_THAT(odom_node.grants.publish, ElementsAre("/odom", "/time_health"));
  EXPECT_TRUE(odom_node.grants.subscribe.empty());
  const ks::EnclaveSummary& vo = listed->at(1);
  EXPECT_EQ(vo.enclave, "/ravon/vo");
  EXPECT_THAT(vo.grants.publish, ElementsAre("/vo/*", "/tf", "/local_map", "/time_health"));
  EXPECT_THAT(vo.grants.subscribe, ElementsAre("/odom"));
  const ks::EnclaveSummary& viewer = listed->at(2);
  EXPECT_EQ(viewer.enclave, "/tools/viewer");
  EXPECT_THAT(viewer.grants.subscribe, ElementsAre("/vo/odom", "/local_map", "/vo_*"));
  const auto left = viewer.not_after - std::chrono::system_clock::now();
  EXPECT_GT(left, std::chrono::days{30} - std::chrono::minutes{5});
  EXPECT_LE(left, std::chrono::days{30});
}

TEST_F(KeystoreTest, ListNamesABadEnclave) {
  ASSERT_TRUE(replace_in_file(enclave("/ravon/odom_node") / "permissions.p7s", "rt/odom", "rt/odon"));
  auto listed = ks::list_enclaves(root_);
  ASSERT_FALSE(listed);
  EXPECT_THAT(listed.error().message, StartsWith((enclave("/ravon/odom_node") / "permissions.p7s").string()));
  EXPECT_THAT(listed.error().message, HasSubstr("tampered"));
}

TEST(KeystoreListTest, RefusesAFolderThatIsNoKeystore) {
  TempFolder dir;
  auto listed = ks::list_enclaves(dir.path());
  ASSERT_FALSE(listed);
  EXPECT_EQ(listed.error().message, (dir.path() / "enclaves").string() + ": missing: not a keystore");
}

}  // namespace
