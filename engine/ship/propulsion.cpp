#include "ship/propulsion.h"

#include <algorithm>
#include <cmath>

namespace icedem {

double open_water_resistance(const OpenWater& ow, double speed) {
  const double v = std::abs(speed);
  if (v <= 0 || ow.length <= 0) return 0;
  // Below Re = 1e3 the correlation line is meaningless (log10 Re - 2 -> 0); a ship that slow
  // has no resistance worth the name, so the line is held at its Re = 1e5 value there.
  const double re = std::max(v * ow.length / ow.kinematic_viscosity, 1e5);
  const double lg = std::log10(re) - 2;
  const double cf = 0.075 / (lg * lg);
  const double r = (1 + ow.form_factor) * cf * 0.5 * ow.density * ow.wetted_area * v * v;
  return speed < 0 ? -r : r;
}

double thrust_at(const Thrust& t, double speed) {
  if (t.mode == Thrust::Mode::kConstant) return t.thrust;
  const double v = std::max(speed, 0.0);
  if (v * t.bollard_pull >= t.efficiency * t.power) return t.efficiency * t.power / v;
  return t.bollard_pull;
}

double bollard_pull_estimate(double power_w, double propeller_diameter_m, double k_e) {
  return 1e3 * k_e * std::pow(power_w / 1e3 * propeller_diameter_m, 2.0 / 3.0);
}

}  // namespace icedem
