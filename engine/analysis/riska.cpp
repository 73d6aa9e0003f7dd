#include "analysis/riska.h"

#include <cmath>
#include <stdexcept>

namespace icedem::analysis {

RiskaResult riska(const RiskaInput& in) {
  const double L = in.length_m, B = in.beam_m, T = in.draft_m, h = in.ice_thickness_m;
  const double Lpar = in.parallel_midbody_m, Lbow = in.bow_length_m, phi = in.stem_angle_deg;
  if (!(L > 0 && B > 0 && T > 0 && h > 0 && Lpar >= 0 && Lbow >= 0 && in.speed_m_s >= 0))
    throw std::invalid_argument("riska: non-physical hull, ice or speed input");
  using K = RiskaCoefficients;
  const double c1_kN =
      K::f1 * B * Lpar * h / (2.0 * T / B + 1.0) +
      (1.0 + 0.021 * phi) * (K::f2 * B * h * h + K::f3 * Lbow * h * h + K::f4 * B * Lbow * h);
  const double c2_kN = (1.0 + 0.063 * phi) * (K::g1 * std::pow(h, 1.5) + K::g2 * B * h) +
                       K::g3 * h * (1.0 + 1.2 * T / B) * B * B / std::sqrt(L);
  RiskaResult r;
  r.c1_N = 1e3 * c1_kN;
  r.c2_N_s_per_m = 1e3 * c2_kN;
  r.total_N = r.c1_N + r.c2_N_s_per_m * in.speed_m_s;
  return r;
}

}  // namespace icedem::analysis
