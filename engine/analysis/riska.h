// Riska et al. (1997) level-ice resistance, R = C1 + C2 v: the form behind the power
// requirement of the Finnish-Swedish Ice Class Rules.
//
// Source: K. Riska, M. Wilhelmson, K. Englund, T. Leiviska (1997), "Performance of
// merchant vessels in ice in the Baltic", Winter Navigation Research Board, Research
// Report No. 52, Helsinki. The original report was not at hand: the form and the seven
// constants below are as reproduced in the secondary literature and were checked against
// one independent public implementation (same form, same constants, same kN units):
//
//   C1 = f1 B L_par h / (2 T / B + 1) + (1 + 0.021 phi)(f2 B h^2 + f3 L_bow h^2 + f4 B L_bow h)
//   C2 = (1 + 0.063 phi)(g1 h^1.5 + g2 B h) + g3 h (1 + 1.2 T / B) B^2 / sqrt(L)
//   f1 = 0.23, f2 = 4.58, f3 = 1.47, f4 = 0.29 kN/m^3
//   g1 = 18.9 kN/(m/s m^1.5), g2 = 0.67 kN/(m/s m^2), g3 = 1.55 kN/(m/s m^2.5)
//
// phi is the stem angle in DEGREES (the 0.021 and 0.063 are per degree). The lengths
// are in m and the formula's native unit is kN; this code converts and returns N.
// The formula is a regression on Baltic merchant ships in level ice: use it as a second,
// independent estimate next to Lindqvist, not as a truth for an icebreaker bow.
#pragma once

namespace icedem::analysis {

struct RiskaInput {
  double length_m = 160.0;           // L, ship length (m; Lpp, ~ waterline length)
  double beam_m = 27.0;              // B, breadth (m)
  double draft_m = 9.0;              // T, draught (m)
  double parallel_midbody_m = 80.0;  // L_par, length of the parallel midbody at the water line (m)
  double bow_length_m = 40.0;        // L_bow, stem to full beam at the water line (m)
  double stem_angle_deg = 30.0;      // phi, stem angle from horizontal (DEGREES)
  double ice_thickness_m = 0.6;      // h (m)
  double speed_m_s = 1.0;            // v (m/s)
};

struct RiskaResult {
  double c1_N = 0;          // C1, speed-independent part (N)
  double c2_N_s_per_m = 0;  // C2, resistance per unit speed (N per m/s)
  double total_N = 0;       // C1 + C2 v (N)
};

// The seven constants in the formula's own units (kN based); see the header comment.
struct RiskaCoefficients {
  static constexpr double f1 = 0.23, f2 = 4.58, f3 = 1.47, f4 = 0.29;  // kN/m^3
  static constexpr double g1 = 18.9;                                   // kN/(m/s m^1.5)
  static constexpr double g2 = 0.67;                                   // kN/(m/s m^2)
  static constexpr double g3 = 1.55;                                   // kN/(m/s m^2.5)
};

// Throws std::invalid_argument for non-positive L, B, T, h, negative L_par, L_bow, v.
RiskaResult riska(const RiskaInput& in);

}  // namespace icedem::analysis
