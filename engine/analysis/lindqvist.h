// Lindqvist (1989) level-ice resistance of a ship, with its three parts kept apart.
//
// Source: G. Lindqvist, "A straightforward method for calculation of ice resistance of
// ships", POAC'89, Lulea, pp. 722-735; formulas exactly as written in
// /work/shared/reference/validation.md ("Level-ice resistance: Lindqvist (1989)").
//
//   psi = atan(tan phi / sin alpha)       (normal angle of the bow surface at the stem)
//   R_c = 1/2 sigma_f h^2 (tan phi + mu cos phi / cos psi) / (1 - mu sin phi / cos psi)
//   R_b = 27/64 sigma_f B h^1.5 / sqrt(E / (12 (1 - nu^2) g rho_w))
//         (tan psi + mu cos phi / (sin alpha cos psi)) (1 + 1 / cos psi)
//   R_s = (rho_w - rho_i) g h B [T (B + T) / (B + 2 T)
//         + mu (0.7 L - T / tan phi - B / (4 tan alpha)
//               + T cos phi cos psi sqrt(1 / sin^2 phi + 1 / tan^2 alpha))]
//   R   = (R_c + R_b)(1 + 1.4 v / sqrt(g h)) + R_s (1 + 9.4 v / sqrt(g L))
//
// SI units throughout; every force is in N. Angles are in radians (see deg_to_rad).
#pragma once

namespace icedem::analysis {

constexpr double deg_to_rad(double deg) {
  return deg * 3.14159265358979323846 / 180.0;
}
constexpr double rad_to_deg(double rad) {
  return rad * 180.0 / 3.14159265358979323846;
}

struct LindqvistInput {
  // Hull
  double length_m = 160.0;  // L, waterline length (m)
  double beam_m = 27.0;     // B, waterline breadth (m)
  double draft_m = 9.0;     // T, draught (m)
  double stem_angle_rad =
      deg_to_rad(30.0);  // phi, stem angle from horizontal at the water line (rad), 30 deg
  double entrance_angle_rad =
      deg_to_rad(30.0);  // alpha, waterline entrance half-angle (rad), 30 deg
  // Ice
  double ice_thickness_m = 0.6;         // h (m)
  double flexural_strength_pa = 0.5e6;  // sigma_f (Pa)
  double youngs_modulus_pa = 2.0e9;     // E (Pa)
  double poisson = 0.3;                 // nu (-)
  double friction = 0.1;                // mu, hull-ice friction coefficient (-)
  double ice_density = 970.0;           // rho_i (kg/m^3)
  double water_density = 1025.0;        // rho_w (kg/m^3)
  double gravity = 9.81;                // g (m/s^2)
  // Motion
  double speed_m_s = 1.0;  // v, ship speed (m/s)
};

struct LindqvistResult {
  double psi_rad = 0;                  // atan(tan phi / sin alpha) (rad)
  double crushing_N = 0;               // R_c at zero speed (N)
  double bending_N = 0;                // R_b at zero speed (N)
  double submersion_N = 0;             // R_s at zero speed (N)
  double crush_bend_speed_factor = 1;  // 1 + 1.4 v / sqrt(g h) (-)
  double submersion_speed_factor = 1;  // 1 + 9.4 v / sqrt(g L) (-)
  double total_N = 0;                  // (R_c + R_b) * first factor + R_s * second factor (N)
};

// Throws std::invalid_argument for non-physical input (non-positive dimensions, angles
// outside (0, 90) deg, rho_i >= rho_w, or a friction so large that the crushing
// denominator 1 - mu sin phi / cos psi is not positive).
LindqvistResult lindqvist(const LindqvistInput& in);

}  // namespace icedem::analysis
