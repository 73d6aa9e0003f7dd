#include "ship/propulsion.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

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

double thrust_at(const Thrust& t, double speed, double time) {
  if (t.mode == Thrust::Mode::kConstant) return t.thrust;
  if (t.mode == Thrust::Mode::kTable) {
    if (speed <= t.x.front()) return t.y.front();
    if (speed >= t.x.back()) return t.y.back();
    const size_t k = static_cast<size_t>(std::upper_bound(t.x.begin(), t.x.end(), speed) -
                                         t.x.begin());  // t.x[k - 1] <= speed < t.x[k]
    const double f = (speed - t.x[k - 1]) / (t.x[k] - t.x[k - 1]);
    return t.y[k - 1] + f * (t.y[k] - t.y[k - 1]);
  }
  if (t.mode == Thrust::Mode::kSchedule) {
    if (time < t.x.front()) return 0;  // before the first entry: no thrust
    const size_t k =
        static_cast<size_t>(std::upper_bound(t.x.begin(), t.x.end(), time) - t.x.begin());
    return t.y[k - 1];
  }
  const double v = std::max(speed, 0.0);
  if (v * t.bollard_pull >= t.efficiency * t.power) return t.efficiency * t.power / v;
  return t.bollard_pull;
}

const char* thrust_mode_name(Thrust::Mode mode) {
  switch (mode) {
    case Thrust::Mode::kConstant:
      return "constant";
    case Thrust::Mode::kPower:
      return "power";
    case Thrust::Mode::kTable:
      return "table";
    case Thrust::Mode::kSchedule:
      return "schedule";
  }
  return "";
}

std::string parse_pairs(const std::string& text, std::vector<double>* x, std::vector<double>* y) {
  x->clear(), y->clear();
  std::stringstream in(text);
  std::string item;
  int n = 0;
  while (std::getline(in, item, ',')) {
    ++n;
    const auto colon = item.find(':');
    char* end = nullptr;
    const std::string a = colon == std::string::npos ? item : item.substr(0, colon);
    const std::string b = colon == std::string::npos ? "" : item.substr(colon + 1);
    const double va = std::strtod(a.c_str(), &end);
    const bool a_ok = end != a.c_str() &&
                      a.find_first_not_of(" \t", size_t(end - a.c_str())) == std::string::npos;
    const double vb = std::strtod(b.c_str(), &end);
    const bool b_ok = end != b.c_str() &&
                      b.find_first_not_of(" \t", size_t(end - b.c_str())) == std::string::npos;
    if (colon == std::string::npos || !a_ok || !b_ok || !std::isfinite(va) || !std::isfinite(vb))
      return "entry " + std::to_string(n) + " \"" + item + "\": expected two numbers as a:b";
    if (!x->empty() && !(va > x->back()))
      return "entry " + std::to_string(n) + " \"" + item +
             "\": its first number must exceed the "
             "one before";
    x->push_back(va), y->push_back(vb);
  }
  if (x->empty()) return "no entries: expected a:b, a:b, ...";
  return "";
}

double bollard_pull_estimate(double power_w, double propeller_diameter_m, double k_e) {
  return 1e3 * k_e * std::pow(power_w / 1e3 * propeller_diameter_m, 2.0 / 3.0);
}

}  // namespace icedem
