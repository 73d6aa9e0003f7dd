// Propulsion and open-water resistance of a free hull (issue 16 item 2).
#pragma once
#include <string>
#include <vector>

namespace icedem {

// Open-water (calm water, no ice) resistance R_ow(v), N: frictional resistance by the ITTC
// 1957 model-ship correlation line, C_F = 0.075 / (log10 Re - 2)^2 with Re = v L / nu, raised
// by a form factor: R_ow = (1 + k) C_F 1/2 rho S v^2. Wave resistance is left out: at the
// Froude numbers of ships in ice (Fn = v / sqrt(g L) below 0.15) it is a small part of R_ow.
// (ITTC Recommended Procedures 7.5-02-03-01.4, 1978 performance prediction method.)
struct OpenWater {
  double density = 1025;                 // kg/m^3
  double kinematic_viscosity = 1.83e-6;  // m^2/s (sea water at 0 C)
  double wetted_area = 0;                // m^2, S, from the mesh at the draft
  double length = 0;                     // m, L at the water line
  double form_factor = 0.2;              // k
};
double open_water_resistance(const OpenWater& ow, double speed);  // N, >= 0, odd in speed

// Thrust T(v, t), N, along the ship's x axis (negative: astern). One of:
//   kConstant: T = thrust;
//   kPower: T = eta P / v, capped at the bollard pull (ramming stops the ship, and eta P / v
//     is infinite at rest);
//   kTable: T(v) interpolated linearly in a table of speeds, held at its ends;
//   kSchedule: T(t) from a schedule of times, each thrust held until the next time (a scripted
//     manoeuvre: ram, back off, ram again).
struct Thrust {
  enum class Mode { kConstant, kPower, kTable, kSchedule } mode = Mode::kConstant;
  double thrust = 0;         // N (kConstant)
  double power = 0;          // W, delivered (kPower)
  double efficiency = 0;     // eta_D, thrust power over delivered power (kPower)
  double bollard_pull = 0;   // N, the cap (kPower)
  std::vector<double> x, y;  // kTable: speeds (m/s) and thrusts (N); kSchedule: times (s), N
};
double thrust_at(const Thrust& t, double speed, double time);  // N
const char* thrust_mode_name(Thrust::Mode mode);  // "constant", "power", "table", "schedule"

// Reads "a:b, a:b, ..." (numbers, a strictly increasing) into x and y. Returns an empty string,
// or what is wrong, naming the entry.
std::string parse_pairs(const std::string& text, std::vector<double>* x, std::vector<double>* y);

// The bollard pull of the Finnish-Swedish ice class rules' net thrust (Juva and Riska 2002,
// "On the power requirement in the Finnish-Swedish ice class rules", Helsinki University of
// Technology, Ship Laboratory M-266): T_B = K_e (P_D D_P)^(2/3), T_B in kN, P_D in kW, D_P in
// m; K_e = 0.78 for one open propeller. N from W and m.
double bollard_pull_estimate(double power_w, double propeller_diameter_m, double k_e = 0.78);

}  // namespace icedem
