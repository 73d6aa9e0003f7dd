// Wall-clock seconds and call counts per part of the step, so a scene shows what it pays for.
#pragma once
#include <chrono>

namespace icedem {

enum class Part {
  kNeighbour,
  kContacts,
  kBonds,
  kHull,
  kWater,
  kBoundary,
  kIntegrate,
  kSleep,
  kOutput,
  kWindow,  // the moving window's shifts (sim/ice_window.h)
  kCount
};
inline const char* part_name(Part p) {
  static const char* names[] = {
      "neighbour_search", "contacts",    "bonds", "hull_contact", "water",
      "boundary",         "integration", "sleep", "output",       "window"};
  return names[static_cast<int>(p)];
}

struct StepTimers {
  double seconds[static_cast<int>(Part::kCount)] = {};
  long long calls[static_cast<int>(Part::kCount)] = {};
};

// Adds the lifetime of the scope to one part.
class ScopedTimer {
 public:
  ScopedTimer(StepTimers& t, Part p) : t_(t), p_(static_cast<int>(p)), start_(Clock::now()) {}
  ~ScopedTimer() {
    t_.seconds[p_] += std::chrono::duration<double>(Clock::now() - start_).count();
    t_.calls[p_] += 1;
  }

 private:
  using Clock = std::chrono::steady_clock;
  StepTimers& t_;
  int p_;
  Clock::time_point start_;
};

}  // namespace icedem
