// A parametric icebreaker hull: wall sides, flat bottom and deck, a transom stern and a
// wedge bow made of two planes, set by the stem angle phi (from horizontal) and the
// waterline entrance half-angle alpha, the two angles of Lindqvist's formula. An optional
// aft body (stern run) narrows the beam and raises the bottom linearly to the transom, which
// sets the block coefficient of a real ship's displacement at its length, beam and draft.
#pragma once
#include "geometry/mesh.h"

namespace icedem {

struct HullSpec {
  double length = 160.0;             // m, L (Table 1), stem at deck to transom
  double beam = 27.0;                // m, B (Table 1)
  double depth = 14.0;               // m, H (Table 1), keel to deck
  double draft = 9.0;                // m, design waterline above the keel (Table 1)
  double stem_angle_deg = 30.0;      // phi, stem line from horizontal (validation.md)
  double entrance_angle_deg = 30.0;  // alpha, waterline half-angle (validation.md)
  double cell = 1.5;                 // m, target edge length of the triangles
  // The aft body: over its last `stern_run` metres the hull's half-beam narrows linearly to
  // the transom's and its bottom rises linearly to `transom_rise` above the keel (sides stay
  // vertical, the deck at H). 0 = none: wall sides and flat bottom to the transom.
  double stern_run = 0.0;     // m
  double transom_beam = 0.0;  // m, beam at the transom (0 = the full beam B)
  double transom_rise = 0.0;  // m, height of the transom's lower edge above the keel
};

// Closed, outward-oriented mesh with origin at the keel, midships, on the centre line.
// Throws MeshError when the angles do not fit the length, or the stern run does not fit
// abaft the bow or its transom is wider than B or higher than H.
TriMesh generate_hull(const HullSpec& spec);

}  // namespace icedem
