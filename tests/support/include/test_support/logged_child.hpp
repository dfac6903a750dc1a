#pragma once
// Runs a program as a child process with its stdout and stderr in a log file, for the tests that drive the
// apps as a user would.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace ravon::test_support {

// Starts arguments[0] (a path) with the rest as its arguments; the child exits 126 if the log cannot be
// opened and 127 if the program cannot be executed.
inline pid_t spawn_logged(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
  std::fflush(nullptr);  // else the child's copy of what this process has buffered is written twice
  const pid_t child = fork();
  if (child == 0) {
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return child;
}

// Runs it to the end: its exit status, or -1 where it did not exit normally.
inline int run_logged(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
  const pid_t child = spawn_logged(arguments, log);
  int status = 0;
  if (waitpid(child, &status, 0) != child || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace ravon::test_support
