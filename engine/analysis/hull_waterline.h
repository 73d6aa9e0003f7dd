// Waterline dimensions of the engine's parametric wedge-bow hull, as inputs for the
// Lindqvist and Riska formulas and for the stage rules (L_bow).
//
// Mirrors geometry/hull_generator.cpp: wall sides, flat bottom, transom stern, and a bow
// of two planes; `length` runs from the stem at the deck to the transom, and the stem line
// rises at phi from horizontal, so at the water line (z = draft) the stem lies
// (depth - draft) / tan(phi) aft of its deck position. The two bow planes meet the full
// beam B/2 / tan(alpha) aft of the waterline stem. All lengths in m, angles in degrees.
// If hull_generator.cpp changes its shape, this must follow.
#pragma once

namespace icedem::analysis {

struct WaterlineDimensions {
  double stem_rake_m = 0;  // (depth - draft) / tan phi: deck stem ahead of waterline stem (m)
  double waterline_length_m = 0;  // length - stem rake (m)
  double bow_length_m = 0;        // L_bow = (B / 2) / tan alpha, waterline stem to full beam (m)
  double parallel_midbody_m =
      0;  // L_par = waterline length - L_bow (wall sides to the transom) (m)
};

// Throws std::invalid_argument for non-positive sizes, draft > depth, angles outside
// (0, 90) deg, or a bow longer than the waterline.
WaterlineDimensions wedge_hull_waterline(double length_m, double beam_m, double depth_m,
                                         double draft_m, double stem_angle_deg,
                                         double entrance_angle_deg);

}  // namespace icedem::analysis
