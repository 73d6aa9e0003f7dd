// Helpers for tests that drive the icedem program: run it, read its files.
#pragma once
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace icedem::test {

// True when the suite runs under the sanitizers (scripts/test-sanitize.sh sets
// ICEDEM_TEST_SHORT=1): the longest run-based tests then simulate less time. Their assertions
// stay the same; the normal build runs them at full length.
inline bool short_runs() {
  const char* e = std::getenv("ICEDEM_TEST_SHORT");
  return e && e[0] == '1';
}

inline std::string source(const std::string& rel) {
  return std::string(ICEDEM_SOURCE_DIR) + "/" + rel;
}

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

// A number written so that reading it back gives the same double (for --set KEY=VALUE).
inline std::string exact(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// A CSV file of numbers with a header row (energy.csv, forces.csv), its columns found by
// name so that a new column cannot shift them.
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;  // the rows with one number per column
  bool finite = true;     // no cell that is not a finite number, and no row of another length
  std::string first_bad;  // "file: 'line'" of the first row that made `finite` false
  size_t col(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::runtime_error("no column '" + name + "' in the CSV header");
    return static_cast<size_t>(it - names.begin());
  }
};

inline Csv read_csv(const std::filesystem::path& p) {
  Csv c;
  std::istringstream in(slurp(p));
  std::string line, cell;
  if (std::getline(in, line))
    for (std::istringstream s(line); std::getline(s, cell, ',');) c.names.push_back(cell);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> v;
    bool ok = true;
    for (std::istringstream s(line); std::getline(s, cell, ',');) {
      char* end = nullptr;
      v.push_back(std::strtod(cell.c_str(), &end));
      ok = ok && end != cell.c_str() && std::isfinite(v.back());
    }
    ok = ok && v.size() == c.names.size();
    if (!ok && c.finite) c.first_bad = p.filename().string() + ": '" + line + "'";
    c.finite = c.finite && ok;
    if (v.size() == c.names.size()) c.rows.push_back(std::move(v));
  }
  return c;
}

// A fresh, empty folder under the system temp dir for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() /
           ("icedem-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace icedem::test
