// Shared by tests/test_fuzz_scene.cpp and tests/test_fuzz_mesh.cpp: a deterministic
// mutator (byte flips, insertions, deletions, truncation, splicing, huge numbers,
// NaN/inf, deep nesting, very long lines) and a runner that feeds one input to a reader
// in a forked child, so a crash, a hang (its CPU-time budget spent) or a huge allocation
// (address-space limit, not under AddressSanitizer) shows up as an outcome instead of killing the
// suite.
#pragma once
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace icedem::fuzz {

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

inline void write_bytes(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

inline std::vector<std::filesystem::path> corpus(const std::filesystem::path& dir,
                                                 const std::vector<std::string>& exts) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    for (const auto& x : exts)
      if (e.path().extension() == x) out.push_back(e.path());
  std::sort(out.begin(), out.end());  // directory order is not stable
  return out;
}

class Mutator {
 public:
  Mutator(uint64_t seed, std::vector<std::string> seeds, std::vector<std::string> tokens)
      : seed_(seed), rng_(seed), seeds_(std::move(seeds)), tokens_(std::move(tokens)) {}

  // Input number k, a function of (seed, k) alone, so any process can rebuild it.
  std::string input(uint64_t k, std::string* what, size_t* seed_index = nullptr) {
    rng_.seed(seed_ * 0x9E3779B97F4A7C15ull + k);
    return next(what, seed_index);
  }

  size_t below(size_t n) { return n == 0 ? 0 : static_cast<size_t>(rng_() % n); }
  const std::string& seed(size_t k) const { return seeds_[k]; }
  size_t seed_count() const { return seeds_.size(); }

  // One mutated input: a random seed with 1..4 stacked mutations. `what` names them.
  std::string next(std::string* what, size_t* seed_index = nullptr) {
    const size_t si = below(seeds_.size());
    if (seed_index) *seed_index = si;
    std::string s = seeds_[si];
    const size_t n = 1 + below(4);
    std::string w;
    for (size_t k = 0; k < n; ++k) {
      const std::string m = mutate(s);
      if (k) w.push_back('+');
      w.append(m);
    }
    if (what) *what = w;
    return s;
  }

 private:
  uint64_t seed_;
  std::mt19937_64 rng_;
  std::vector<std::string> seeds_, tokens_;

  // Position of a number in s (or a random position).
  size_t number_at(const std::string& s) {
    std::vector<size_t> starts;
    for (size_t i = 0; i < s.size(); ++i)
      if (std::isdigit(static_cast<unsigned char>(s[i])) &&
          (i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1]))))
        starts.push_back(i);
    return starts.empty() ? below(s.size() + 1) : starts[below(starts.size())];
  }

  std::string mutate(std::string& s) {
    static const char* kNumbers[] = {"nan",
                                     "-nan",
                                     "inf",
                                     "-inf",
                                     "+inf",
                                     "1e308",
                                     "1e309",
                                     "-1e309",
                                     "4.9e-324",
                                     "1e-400",
                                     "0",
                                     "-0",
                                     "-0.0",
                                     "9223372036854775807",
                                     "9223372036854775808",
                                     "-9223372036854775809",
                                     "18446744073709551616",
                                     "99999999999999999999999999999999999999",
                                     "0x7fffffffffffffff",
                                     "1__0",
                                     "0.",
                                     ".5",
                                     "1e",
                                     "2147483648",
                                     "-2147483649",
                                     "4294967296",
                                     "1e+99999",
                                     "NaN",
                                     "Infinity",
                                     "3.4028235e38",
                                     "1.0e-45"};
    switch (below(12)) {
      case 0: {  // flip bits
        if (s.empty()) return "flip(empty)";
        for (size_t k = 0, n = 1 + below(8); k < n; ++k)
          s[below(s.size())] ^= static_cast<char>(1u << below(8));
        return "flip";
      }
      case 1: {  // random bytes
        std::string ins;
        for (size_t k = 0, n = 1 + below(16); k < n; ++k) ins += static_cast<char>(below(256));
        s.insert(below(s.size() + 1), ins);
        return "insert-bytes";
      }
      case 2: {  // a token of the format
        s.insert(below(s.size() + 1),
                 tokens_.empty() ? std::string("\n") : tokens_[below(tokens_.size())]);
        return "insert-token";
      }
      case 3: {  // delete a range
        if (s.empty()) return "delete(empty)";
        const size_t a = below(s.size()), n = 1 + below(std::min<size_t>(s.size() - a, 64));
        s.erase(a, n);
        return "delete";
      }
      case 4: {  // truncate
        s.resize(below(s.size() + 1));
        return "truncate";
      }
      case 5: {  // splice with another seed
        const std::string& o = seeds_[below(seeds_.size())];
        const size_t a = below(s.size() + 1), b = below(o.size() + 1);
        s = s.substr(0, a) + o.substr(b);
        return "splice";
      }
      case 6: {  // replace a number by a huge / tiny / non-finite one
        const size_t at = number_at(s);
        size_t e = at;
        while (e < s.size() && (std::isalnum(static_cast<unsigned char>(s[e])) || s[e] == '.' ||
                                s[e] == '-' || s[e] == '+' || s[e] == '_'))
          ++e;
        s.replace(at, e - at, kNumbers[below(sizeof kNumbers / sizeof *kNumbers)]);
        return "number";
      }
      case 7: {  // deep nesting
        const size_t depth = 1 + below(20000);
        const size_t kind = below(3);
        const std::string open = kind == 0 ? "[" : (kind == 1 ? "{a=" : "[["),
                          close = kind == 0 ? "]" : (kind == 1 ? "}" : "]]");
        std::string nest = "\nx = ";
        for (size_t k = 0; k < depth; ++k) nest += open;
        if (below(2))
          for (size_t k = 0; k < depth; ++k) nest += close;
        s.insert(below(s.size() + 1), nest + "\n");
        return "nest" + std::to_string(depth);
      }
      case 8: {  // a very long line
        const size_t len = 1000 + below(1'200'000);
        const char c = "a1\" [.=#\\"[below(10)];
        s.insert(below(s.size() + 1), "\n" + std::string(len, c) + (below(2) ? "\n" : ""));
        return "long" + std::to_string(len);
      }
      case 9: {  // duplicate a chunk
        if (s.empty()) return "dup(empty)";
        const size_t a = below(s.size()), n = 1 + below(std::min<size_t>(s.size() - a, 256));
        const std::string chunk = s.substr(a, n);
        for (size_t k = 0, m = 1 + below(8); k < m; ++k) s.insert(below(s.size() + 1), chunk);
        return "dup";
      }
      case 10: {  // interesting bytes
        static const char kBytes[] = {'\0',   '\r', '\n', '\t', '\x7f', '\xff', '\xc3',
                                      '\x80', '"',  '\'', '\\', '#',    '='};
        for (size_t k = 0, n = 1 + below(4); k < n; ++k)
          s.insert(below(s.size() + 1), 1, kBytes[below(sizeof kBytes)]);
        return "bytes";
      }
      default: {  // swap two lines
        std::vector<std::string> lines;
        std::istringstream in(s);
        for (std::string l; std::getline(in, l);) lines.push_back(l);
        if (lines.size() < 2) return "swap(short)";
        std::swap(lines[below(lines.size())], lines[below(lines.size())]);
        s.clear();
        for (const auto& l : lines) s += l + "\n";
        return "swap";
      }
    }
  }
};

// What happened to one input.
enum class Outcome {
  kAccepted,
  kRejected,
  kEmptyMessage,
  kOtherException,
  kCrash,
  kHang,
  kOutOfMemory
};

inline const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kAccepted:
      return "accepted";
    case Outcome::kRejected:
      return "rejected with a message";
    case Outcome::kEmptyMessage:
      return "rejected with an EMPTY message";
    case Outcome::kOtherException:
      return "threw an exception of another type";
    case Outcome::kCrash:
      return "CRASHED";
    case Outcome::kHang:
      return "HUNG";
    case Outcome::kOutOfMemory:
      return "needed too much memory";
  }
  return "?";
}

// The time budget of one input in a child: `seconds` of the child's own CPU time (SIGPROF),
// so a loaded machine (other tests, a study beside them) does not make a slow-but-finite input
// look hung, with a wall-clock alarm at ten times that as the backstop for an input that
// blocks without using the CPU (SIGALRM). Both count as a hang.
inline void arm_time_budget(unsigned seconds) {
  itimerval cpu{};
  cpu.it_value.tv_sec = static_cast<time_t>(seconds);
  setitimer(ITIMER_PROF, &cpu, nullptr);
  alarm(10 * seconds);
}
inline bool hung(int status) {
  return WIFSIGNALED(status) && (WTERMSIG(status) == SIGPROF || WTERMSIG(status) == SIGALRM);
}
// The child's CPU time so far (s), the measure of an input's cost here.
inline double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Runs `body` in a forked child. body returns 0 accepted, 1 rejected with a message,
// 2 empty message, 3 other exception. The child is killed after `seconds` and limited to
// `max_bytes` of address space (0 = no limit; ignored under AddressSanitizer).
inline Outcome run_isolated(const std::function<int()>& body, unsigned seconds,
                            unsigned long long max_bytes) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0)
    return body() == 0 ? Outcome::kAccepted : Outcome::kRejected;  // cannot fork: run here
  if (pid == 0) {
    arm_time_budget(seconds);
#if !defined(__SANITIZE_ADDRESS__)
    if (max_bytes) {
      rlimit r{max_bytes, max_bytes};
      setrlimit(RLIMIT_AS, &r);
    }
#else
    (void)max_bytes;
#endif
    // Exit codes 10.. so that a sanitizer's report (exit code 1) counts as a crash.
    int rc = 13;
    try {
      rc = 10 + body();
    } catch (const std::bad_alloc&) {
      rc = 14;
    } catch (...) {
      rc = 13;
    }
    std::fflush(nullptr);
    _exit(rc);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (std::getenv("ICEDEM_FUZZ_DEBUG"))
    std::fprintf(stderr, "child status %d signaled %d sig %d exit %d\n", status,
                 WIFSIGNALED(status), WIFSIGNALED(status) ? WTERMSIG(status) : 0,
                 WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  if (WIFSIGNALED(status)) return hung(status) ? Outcome::kHang : Outcome::kCrash;
  switch (WEXITSTATUS(status)) {
    case 10:
      return Outcome::kAccepted;
    case 11:
      return Outcome::kRejected;
    case 12:
      return Outcome::kEmptyMessage;
    case 13:
      return Outcome::kOtherException;
    case 14:
      return Outcome::kOutOfMemory;
    default:
      return Outcome::kCrash;  // a sanitizer report or an abort by exit code
  }
}

// Runs body(k) for k in [0, n) in forked children, many inputs per child: the child
// reports each result through a pipe, so when it crashes or hangs (its `seconds` of CPU time spent
// on one input) the parent knows the input, records it and starts a new child after it.
// body returns 0 accepted, 1 rejected with a message, 2 empty message, 3 other exception.
// `seconds_out`, when given, receives each input's CPU time (s).
inline std::vector<Outcome> run_batch(size_t n, const std::function<int(size_t)>& body,
                                      unsigned seconds, unsigned long long max_bytes,
                                      std::vector<double>* seconds_out = nullptr) {
  std::vector<Outcome> out(n, Outcome::kCrash);
  if (seconds_out) seconds_out->assign(n, 0.0);
  size_t start = 0;
  while (start < n) {
    int fd[2];
    if (pipe(fd) != 0) throw std::runtime_error("pipe failed");
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      close(fd[0]);
#if !defined(__SANITIZE_ADDRESS__)
      if (max_bytes) {
        rlimit r{max_bytes, max_bytes};
        setrlimit(RLIMIT_AS, &r);
      }
#else
      (void)max_bytes;
#endif
      for (size_t k = start; k < n; ++k) {
        arm_time_budget(seconds);
        const double t0 = cpu_seconds();
        unsigned char rc = 13;
        try {
          rc = static_cast<unsigned char>(10 + body(k));
        } catch (const std::bad_alloc&) {
          rc = 14;
        } catch (...) {
          rc = 13;
        }
        unsigned char msg[1 + sizeof(double)];
        msg[0] = rc;
        const double sec = cpu_seconds() - t0;
        std::memcpy(msg + 1, &sec, sizeof sec);
        if (write(fd[1], msg, sizeof msg) != static_cast<ssize_t>(sizeof msg)) _exit(99);
      }
      close(fd[1]);
      _exit(0);
    }
    close(fd[1]);
    size_t k = start;
    for (;;) {
      unsigned char msg[1 + sizeof(double)];
      size_t have = 0;
      while (have < sizeof msg) {
        const ssize_t got = read(fd[0], msg + have, sizeof msg - have);
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) break;
        have += static_cast<size_t>(got);
      }
      if (have != sizeof msg) break;
      if (seconds_out) std::memcpy(&(*seconds_out)[k], msg + 1, sizeof(double));
      switch (msg[0]) {
        case 10:
          out[k] = Outcome::kAccepted;
          break;
        case 11:
          out[k] = Outcome::kRejected;
          break;
        case 12:
          out[k] = Outcome::kEmptyMessage;
          break;
        case 14:
          out[k] = Outcome::kOutOfMemory;
          break;
        default:
          out[k] = Outcome::kOtherException;
          break;
      }
      ++k;
    }
    close(fd[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (k < n) {  // the child died on input k
      out[k] = hung(status) ? Outcome::kHang : Outcome::kCrash;
      ++k;
    }
    start = k;
  }
  return out;
}

}  // namespace icedem::fuzz
