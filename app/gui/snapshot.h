// A deep copy of a StateView, so the window can draw one frame while the simulation
// thread steps the next (the view's pointers die at the next step), with the run's
// counters at the time of the copy.
#pragma once

#include "view/state_copy.h"

namespace icedem::gui {

struct Snapshot : StateCopy {
  int bonds_broken = 0, bonds_total = 0;
  long long steps = 0;
  double dt = 0;  // s
};

}  // namespace icedem::gui
