#include "analysis/lindqvist.h"

#include <cmath>
#include <stdexcept>

namespace icedem::analysis {

LindqvistResult lindqvist(const LindqvistInput& in) {
  const double L = in.length_m, B = in.beam_m, T = in.draft_m, h = in.ice_thickness_m;
  const double phi = in.stem_angle_rad, alpha = in.entrance_angle_rad;
  const double half_pi = 2.0 * std::atan(1.0);
  if (!(L > 0 && B > 0 && T > 0 && h > 0 && in.gravity > 0 && in.youngs_modulus_pa > 0 &&
        in.flexural_strength_pa >= 0 && in.friction >= 0 && in.speed_m_s >= 0 && in.poisson > -1 &&
        in.poisson < 0.5))
    throw std::invalid_argument("lindqvist: non-physical hull, ice or speed input");
  if (!(phi > 0 && phi < half_pi && alpha > 0 && alpha < half_pi))
    throw std::invalid_argument("lindqvist: phi and alpha must lie in (0, pi/2) rad");
  if (!(in.ice_density > 0 && in.ice_density < in.water_density))
    throw std::invalid_argument("lindqvist: need 0 < rho_i < rho_w");

  const double mu = in.friction, sf = in.flexural_strength_pa, g = in.gravity;
  const double rw = in.water_density, ri = in.ice_density, nu = in.poisson;

  LindqvistResult r;
  const double psi = std::atan(std::tan(phi) / std::sin(alpha));
  r.psi_rad = psi;
  const double cpsi = std::cos(psi);

  // Crushing at the stem.
  const double crush_den = 1.0 - mu * std::sin(phi) / cpsi;
  if (!(crush_den > 0))
    throw std::invalid_argument("lindqvist: 1 - mu sin(phi)/cos(psi) <= 0 (friction too high)");
  r.crushing_N = 0.5 * sf * h * h * (std::tan(phi) + mu * std::cos(phi) / cpsi) / crush_den;

  // Bending: sqrt(E / (12 (1 - nu^2) g rho_w)) has the unit sqrt(m), so h^1.5 / it is in m.
  const double bend_len = std::sqrt(in.youngs_modulus_pa / (12.0 * (1.0 - nu * nu) * g * rw));
  r.bending_N = 27.0 / 64.0 * sf * B * std::pow(h, 1.5) / bend_len *
                (std::tan(psi) + mu * std::cos(phi) / (std::sin(alpha) * cpsi)) *
                (1.0 + 1.0 / cpsi);

  // Submersion (buoyancy of the turned ice plus friction along the hull).
  const double sp = std::sin(phi), ta = std::tan(alpha);
  const double friction_len =
      0.7 * L - T / std::tan(phi) - B / (4.0 * ta) +
      T * std::cos(phi) * cpsi * std::sqrt(1.0 / (sp * sp) + 1.0 / (ta * ta));
  r.submersion_N = (rw - ri) * g * h * B * (T * (B + T) / (B + 2.0 * T) + mu * friction_len);

  r.crush_bend_speed_factor = 1.0 + 1.4 * in.speed_m_s / std::sqrt(g * h);
  r.submersion_speed_factor = 1.0 + 9.4 * in.speed_m_s / std::sqrt(g * L);
  r.total_N = (r.crushing_N + r.bending_N) * r.crush_bend_speed_factor +
              r.submersion_N * r.submersion_speed_factor;
  return r;
}

}  // namespace icedem::analysis
