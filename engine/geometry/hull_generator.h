// A parametric icebreaker hull: wall sides, flat bottom and deck, a transom stern and a
// wedge bow made of two planes, set by the stem angle phi (from horizontal) and the
// waterline entrance half-angle alpha, the two angles of Lindqvist's formula.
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
};

// Closed, outward-oriented mesh with origin at the keel, midships, on the centre line.
// Throws MeshError when the angles do not fit the length.
TriMesh generate_hull(const HullSpec& spec);

}  // namespace icedem
