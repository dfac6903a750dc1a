// DDS Security with real participants on loopback (issue 24): enclaves of a keystore that
// drivers/dds/keystore makes, Cyclone's builtin plugins, and ravon-odom-node in a child process.
// Once a process has a secured participant in a domain, Cyclone refuses it an unsecured one there; ctest
// runs each test in a process of its own. Each process here holds one secured participant at a time, as a
// ravon program does: with two of different permissions at once, Cyclone 0.10.2 refused the second one's
// reader or writer what its own permissions grant. The odometry between two enclaves crosses between
// processes (ThePayloadIsEncryptedOnTheWire, and dds_remote_odometry_vo_tests with the VO).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "drivers/dds/odometry_publisher.hpp"
#include "drivers/dds/odometry_subscriber.hpp"
#include "loopback.hpp"
#include "loopback_capture.hpp"
#include "odometry_collector.hpp"
#include "test_keystore.hpp"

namespace ravon::drivers::dds {
namespace {

using namespace std::chrono_literals;
using dds_testing::ChildProcess;
using dds_testing::OdometryCollector;
using dds_testing::TestKeystore;
using ::testing::HasSubstr;

constexpr const char* kNode = "/ravon/odom_node";
constexpr const char* kVo = "/ravon/vo";

// A keystore with ravon-odom-node's and ravon-vo's enclaves, granted `topic` (the test's private one).
void add_node_and_vo(const TestKeystore& keys, const std::string& topic) {
  ASSERT_TRUE(keys.created()) << keys.created().error().message;
  auto node = keys.add(kNode, {{topic, std::string(kTimeHealthTopic)}, {}});
  ASSERT_TRUE(node) << node.error().message;
  auto vo = keys.add(kVo, {{}, {topic}});
  ASSERT_TRUE(vo) << vo.error().message;
}

TEST(DdsSecurity, AnEnclaveCannotPublishWhatItsPermissionsDoNotGrant) {
  dds_testing::use_loopback_config();
  const std::string topic = dds_testing::private_topic("/odom");
  TestKeystore keys;
  add_node_and_vo(keys, topic);
  auto viewer = keys.add("/ravon/viewer", {{}, {"/vo/*"}});
  ASSERT_TRUE(viewer) << viewer.error().message;

  OdometryPublisherConfig publishing;
  publishing.topic = topic;
  // ravon-vo's enclave may read the odometry but not write it; the viewer's may do neither.
  for (const char* enclave : {kVo, "/ravon/viewer"}) {
    auto participant = keystore::create_participant(keys.settings(enclave));
    ASSERT_TRUE(participant) << participant.error().message;
    auto publisher = OdometryPublisher::create(*participant, publishing);
    ASSERT_FALSE(publisher) << enclave << " may publish " << topic;
    EXPECT_THAT(publisher.error().message, HasSubstr("Not Allowed By Security")) << enclave;
  }
  auto node = keystore::create_participant(keys.settings(kNode));
  ASSERT_TRUE(node) << node.error().message;
  EXPECT_TRUE(OdometryPublisher::create(*node, publishing)) << "the node's own grant";
}

keystore::EnclaveFiles files_in(const TestKeystore& keys, const std::string& enclave) {
  const std::filesystem::path folder = keys.enclave_folder(enclave);
  return {folder / "identity_ca.cert.pem",    folder / "cert.pem",       folder / "key.pem",
          folder / "permissions_ca.cert.pem", folder / "governance.p7s", folder / "permissions.p7s"};
}

TEST(DdsSecurity, EachBadEnclaveIsRefusedAtStartWithItsOwnMessageAndNeverRunsUnsecured) {
  dds_testing::use_loopback_config();
  const std::string topic = dds_testing::private_topic("/odom");
  TestKeystore keys;
  add_node_and_vo(keys, topic);

  // Tampered: one character of the signed grant changed.
  const auto permissions = keys.enclave_folder(kNode) / "permissions.p7s";
  ASSERT_TRUE(keystore_testing::replace_in_file(permissions, "rt" + topic, "rt" + topic + "X"))
      << "the grant is not in the signed text";

  keystore::EnclaveOptions expired;
  expired.not_before = std::chrono::system_clock::now() - std::chrono::days(3);
  expired.validity = std::chrono::days(1);
  ASSERT_TRUE(keys.add("/ravon/expired", {{topic}, {}}, expired));

  TestKeystore other;
  ASSERT_TRUE(other.created());
  ASSERT_TRUE(other.add(kVo, {{}, {topic}}));
  for (const char* file : {"cert.pem", "key.pem"})
    std::filesystem::copy_file(other.enclave_folder(kVo) / file, keys.enclave_folder(kVo) / file,
                               std::filesystem::copy_options::overwrite_existing);

  struct Case {
    const char* what;
    std::string enclave;
    std::filesystem::path file;
  };
  const std::vector<Case> cases{
      {"tampered permissions", kNode, permissions},
      {"expired certificate", "/ravon/expired", keys.enclave_folder("/ravon/expired") / "cert.pem"},
      {"certificate of another CA", kVo, keys.enclave_folder(kVo) / "cert.pem"},
  };
  std::vector<std::string> messages;
  for (const Case& c : cases) {
    auto refused = keystore::create_participant(keys.settings(c.enclave));
    ASSERT_FALSE(refused) << c.what << " was accepted";
    std::printf("%s: %s\n", c.what, refused.error().message.c_str());
    EXPECT_THAT(refused.error().message, HasSubstr(c.file.string())) << c.what;
    messages.push_back(refused.error().message);
    // Without ravon's check, Cyclone refuses the same files: there is no unsecured way round.
    EXPECT_FALSE(Participant::create_secured(files_in(keys, c.enclave))) << c.what;
  }
  EXPECT_NE(messages[0], messages[1]);
  EXPECT_NE(messages[1], messages[2]);
  EXPECT_NE(messages[0], messages[2]);
}

TEST(DdsSecurity, AHalfGivenSettingIsRefused) {
  EXPECT_THAT(keystore::create_participant({"/tmp/keys", ""}).error().message, HasSubstr("needs an enclave"));
  EXPECT_THAT(keystore::create_participant({"", kVo}).error().message, HasSubstr("needs a keystore"));
}

// ravon-odom-node, secured, in a child process publishes odometry whose child_frame_id is `marker`; this
// process subscribes as ravon-vo's enclave and captures the loopback traffic meanwhile.
dds_testing::CaptureResult capture_the_node(keystore::Protection protection, const std::string& marker,
                                            const dds_testing::LoopbackCapture& capture) {
  const std::string topic = dds_testing::private_topic("/odom");
  TestKeystore keys(protection);
  add_node_and_vo(keys, topic);
  auto participant = keystore::create_participant(keys.settings(kVo));
  EXPECT_TRUE(participant) << participant.error().message;
  if (!participant) return {};
  OdometryCollector collected;
  OdometrySubscriberConfig subscribing;
  subscribing.topic = topic;
  auto subscriber = OdometrySubscriber::create(*participant, subscribing, collected.handlers());
  EXPECT_TRUE(subscriber) << subscriber.error().message;
  if (!subscriber) return {};
  ChildProcess node({RAVON_ODOM_NODE, "--topic", topic, "--rate", "100", "--child-frame", marker,
                     "--keystore", keys.root().string(), "--enclave", kNode});
  EXPECT_TRUE(collected.wait_for([](const auto& s, const auto&) { return s.size() >= 20; }, 30s))
      << "nothing from the secured node";
  const std::size_t before = collected.sample_count();
  const dds_testing::CaptureResult result = capture.search(1500ms, marker);
  EXPECT_GT(collected.sample_count(), before + 50) << "the odometry stopped during the capture";
  EXPECT_EQ(node.stop(), 0);
  return result;
}

TEST(DdsSecurity, ThePayloadIsEncryptedOnTheWire) {
  dds_testing::use_loopback_config();
  std::string why;
  const auto capture = dds_testing::LoopbackCapture::open(why);
  if (!capture) GTEST_SKIP() << "no capture of the loopback traffic: " << why;
  const std::string marker = "ravon_wire_marker_" + std::to_string(getpid());

  const auto clear = capture_the_node(keystore::Protection::kNone, marker, *capture);
  std::printf("governance NONE: %zu packets captured, %zu carry the child frame id\n", clear.packets,
              clear.containing);
  EXPECT_GT(clear.containing, 0u) << "the capture does not see the payload even in clear";

  const auto encrypted = capture_the_node(keystore::Protection::kEncrypt, marker, *capture);
  std::printf("governance ENCRYPT: %zu packets captured, %zu carry the child frame id\n", encrypted.packets,
              encrypted.containing);
  EXPECT_GT(encrypted.packets, 100u);
  EXPECT_EQ(encrypted.containing, 0u);
}

struct Finished {
  int exit_code = -1;
  std::string output;
};

Finished run_capturing(const std::string& command) {
  Finished finished;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return finished;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) finished.output += buffer;
  const int status = pclose(pipe);
  finished.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return finished;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

TEST(DdsSecurityApps, AnUnsecuredNodeSaysSoOnceAtStart) {
  dds_testing::use_loopback_config();
  const auto run = run_capturing(std::string(RAVON_ODOM_NODE) + " --duration 0.3 --topic " +
                                 dds_testing::private_topic("/odom"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(count_of(run.output, "DDS security is off"), 1u) << run.output;
}

TEST(DdsSecurityApps, TheNodeAndTheVoStopAtStartOnABadKeystore) {
  dds_testing::use_loopback_config();
  TestKeystore keys;
  add_node_and_vo(keys, "/odom");
  const auto permissions = keys.enclave_folder(kNode) / "permissions.p7s";
  ASSERT_TRUE(keystore_testing::replace_in_file(permissions, "rt/odom", "rt/odon"));
  const auto node = run_capturing(std::string(RAVON_ODOM_NODE) + " --duration 5 --keystore " +
                                  keys.root().string() + " --enclave " + kNode);
  EXPECT_EQ(node.exit_code, 1) << node.output;
  EXPECT_THAT(node.output, HasSubstr(permissions.string()));
  EXPECT_EQ(count_of(node.output, "publishing wheel odometry"), 0u) << "it ran";

  std::filesystem::remove(keys.enclave_folder(kVo) / "key.pem");
  const auto vo = run_capturing(
      std::string(RAVON_VO) + " --sim track20 --max-frames 5 --no-display --output " +
      (keys.root() / "out").string() + " --keystore " + keys.root().string() + " --enclave " + kVo);
  EXPECT_EQ(vo.exit_code, 1) << vo.output;
  EXPECT_THAT(vo.output, HasSubstr((keys.enclave_folder(kVo) / "key.pem").string()));
  EXPECT_EQ(count_of(vo.output, "DDS security is off"), 0u) << "it fell back to unsecured";
}

}  // namespace
}  // namespace ravon::drivers::dds
