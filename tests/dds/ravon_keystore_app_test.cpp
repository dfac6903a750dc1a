// ravon-keystore as a user runs it: create, create-enclave, list, check; and check's refusal.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>

#include "keystore_test_support.hpp"

namespace fs = std::filesystem;
using ravon::keystore_testing::read_text;
using ravon::keystore_testing::replace_in_file;
using ravon::keystore_testing::TempFolder;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

struct ProgramRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

class RavonKeystoreAppTest : public ::testing::Test {
 protected:
  // The program with `arguments` (paths here have no quotes), its stdout read through the pipe, its stderr
  // from a file.
  ProgramRun run(const std::string& arguments) const {
    const fs::path err = dir_.path() / "stderr.txt";
    const std::string command =
        std::string("'") + RAVON_KEYSTORE + "' " + arguments + " 2>'" + err.string() + "'";
    ProgramRun result;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return result;
    char buffer[4096];
    while (const std::size_t got = std::fread(buffer, 1, sizeof buffer, pipe)) result.out.append(buffer, got);
    const int status = ::pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.err = read_text(err);
    return result;
  }

  TempFolder dir_;
  std::string keystore_ = (dir_.path() / "keystore").string();
};

TEST_F(RavonKeystoreAppTest, CreatesListsAndChecksAnEnclave) {
  const ProgramRun created = run("create '" + keystore_ + "' --protection sign --ca-days 30");
  ASSERT_EQ(created.exit_code, 0) << created.err;
  EXPECT_THAT(read_text(dir_.path() / "keystore/enclaves/governance.xml"), HasSubstr(">SIGN<"));
  const ProgramRun enclave =
      run("create-enclave '" + keystore_ + "' /ravon/vo --for ravon-vo --publish /debug --days 10");
  ASSERT_EQ(enclave.exit_code, 0) << enclave.err;

  const ProgramRun listed = run("list '" + keystore_ + "'");
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_THAT(listed.out, HasSubstr("/ravon/vo"));
  EXPECT_THAT(listed.out, HasSubstr("CN=/ravon/vo"));
  EXPECT_THAT(listed.out, HasSubstr("/local_map"));
  EXPECT_THAT(listed.out, HasSubstr("/debug"));
  EXPECT_THAT(listed.out, HasSubstr("subscribe:   /odom"));

  const ProgramRun checked = run("check '" + keystore_ + "' /ravon/vo");
  EXPECT_EQ(checked.exit_code, 0) << checked.err;
  EXPECT_THAT(checked.out, HasSubstr("ok\n"));
  EXPECT_THAT(checked.out, HasSubstr("enclaves/ravon/vo/permissions.p7s"));
}

TEST_F(RavonKeystoreAppTest, CheckRefusesATamperedEnclave) {
  ASSERT_EQ(run("create '" + keystore_ + "'").exit_code, 0);
  ASSERT_EQ(run("create-enclave '" + keystore_ + "' /ravon/vo --for ravon-vo").exit_code, 0);
  const fs::path permissions = dir_.path() / "keystore/enclaves/ravon/vo/permissions.p7s";
  ASSERT_TRUE(replace_in_file(permissions, "rt/odom", "rt/odon"));
  const ProgramRun checked = run("check '" + keystore_ + "' /ravon/vo");
  EXPECT_EQ(checked.exit_code, 1);
  EXPECT_THAT(checked.err, HasSubstr(permissions.string()));
  EXPECT_THAT(checked.err, HasSubstr("tampered"));
  EXPECT_THAT(checked.out, Not(HasSubstr("ok")));
  EXPECT_EQ(run("list '" + keystore_ + "'").exit_code, 1);
}

TEST_F(RavonKeystoreAppTest, RefusesAnEnclaveWithoutGrantsAndBadUsage) {
  ASSERT_EQ(run("create '" + keystore_ + "'").exit_code, 0);
  const ProgramRun again = run("create '" + keystore_ + "'");
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_THAT(again.err, HasSubstr("a keystore exists here"));
  const ProgramRun no_grants = run("create-enclave '" + keystore_ + "' /ravon/idle");
  EXPECT_EQ(no_grants.exit_code, 1);
  EXPECT_THAT(no_grants.err, HasSubstr("no grants"));
  EXPECT_EQ(run("create-enclave '" + keystore_ + "' /ravon/vo --for ravon-unknown").exit_code, 2);
  EXPECT_EQ(run("create '" + keystore_ + "' --protection maybe").exit_code, 2);
  EXPECT_EQ(run("").exit_code, 2);
}

}  // namespace
