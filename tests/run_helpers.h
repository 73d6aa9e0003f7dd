// Helpers for tests that drive the icedem program: run it, read its files.
#pragma once
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace icedem::test {

// True when the suite runs under the sanitizers (scripts/test-sanitize.sh sets
// ICEDEM_TEST_SHORT=1): the longest run-based tests then simulate less time. Their assertions
// stay the same; the normal build runs them at full length.
inline bool short_runs() {
  const char* e = std::getenv("ICEDEM_TEST_SHORT");
  return e && e[0] == '1';
}

inline std::string source(const std::string& rel) { return std::string(ICEDEM_SOURCE_DIR) + "/" + rel; }

// Runs `icedem ARGS` with output to a log; returns the exit code.
inline int icedem(const std::string& args, const std::string& log = "/dev/null") {
  const std::string cmd = std::string(ICEDEM_BINARY) + " " + args + " >" + log + " 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

// A fresh, empty folder under the system temp dir for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("icedem-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace icedem::test
