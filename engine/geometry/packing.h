// Packings of the level-ice cover (issue 13): where the spheres sit, how large they are,
// which pairs are bonded, and how much of the solid plate each stands for.
//   cubic:  the simple cubic lattice, n layers of spheres of diameter h / n, each bonded to
//           its six face neighbours. Cracks on it run along lattice rows.
//   hcp:    hexagonal close packing: triangular layers (six in-plane neighbours) stacked
//           A B A B with layer spacing h / n, spheres of diameter (h / n) sqrt(3/2) so that
//           each touches three above and three below (one layer: diameter h). Twelve bonds
//           per interior sphere; in plane its elasticity is isotropic.
//   random: one layer of polydisperse spheres, radii uniform in r (1 +- ice.radius_spread)
//           about a mean diameter h, at random in plane: placed at random, then pushed apart
//           until no two overlap (an area fraction of 0.80 of discs, near the random close
//           packing of discs, 0.84), and bonded where their surfaces are within 5 % of the
//           mean diameter. Random in plane, so cracks have no row to follow.
// Each sphere stands for its cell of the solid plate: a lattice cell (d^2 h / n for cubic,
// (sqrt 3 / 2) d^2 h / n for hcp) or, for random, the plate's volume shared in proportion to
// the spheres' plan areas. The cells fill the plate exactly: its mass and its buoyancy are
// the solid plate's, whatever the packing.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/vec3.h"

namespace icedem {

enum class PackingType { kCubic, kHcp, kRandom };

// "cubic", "hcp" or "random"; false for anything else.
bool parse_packing(const std::string& name, PackingType* type);
const char* packing_name(PackingType type);

struct PackingSpec {
  PackingType type = PackingType::kCubic;
  double length = 0, width = 0,
         thickness = 0;      // m: the plate [0, length] x [0, width] x [0, thickness]
  double diameter = 0;       // m, requested sphere diameter (sets the layers when layers = 0)
  int layers = 0;            // whole layers through the thickness; 0 = round(thickness / diameter)
  double spacing_ratio = 1;  // cubic: lattice spacing over sphere diameter (< 1: overlapping start)
  double radius_spread = 0;  // random: radii uniform in r_mean (1 +- radius_spread)
  uint64_t seed = 1;         // random: the realisation
  // The plate repeats along x with the period `length` (the moving window's cover, sim/
  // ice_window.h): random places and pushes apart its discs across x = 0 and x = length as
  // across any other line, and the bonds include the pairs that join a sphere near the end to
  // one near the start of the next period. Such a wrapping pair is told by its ends' x
  // differing by more than half the period (Packing::wraps). The lattices' period is their
  // own length, nx times the spacing.
  bool periodic_x = false;
};

struct Packing {
  std::vector<Vec3> pos;                   // m, sphere centres in the plate's frame
  std::vector<double> radius;              // m
  std::vector<double> volume;              // m^3, the plate's volume each stands for
  std::vector<std::pair<int, int>> bonds;  // bonded pairs, i < j, sorted
  double cell_height = 0;                  // m, height of each sphere's cell (thickness / layers)
  double diameter = 0;                     // m: lattices' sphere diameter, random's mean
  int layers = 1;
  double length = 0,
         width = 0;    // m, plan extent the cells fill (volumes sum to length width thickness)
  int nx = 0, ny = 0;  // lattice counts along x and y (0 for random)
  int size() const { return static_cast<int>(pos.size()); }
  // A bond of a periodic packing that joins the end of one period to the start of the next:
  // its lower-x end is in the next period (PackingSpec::periodic_x).
  bool wraps(const std::pair<int, int>& b) const {
    const double dx = pos[b.second].x - pos[b.first].x;
    return dx > 0.5 * length || dx < -0.5 * length;
  }
};

// Layers through the thickness: spec.layers when set, else round(h / d) clamped to >= 1;
// always 1 for random. build_ice_cover and the memory estimate share it.
int packing_layers(const PackingSpec& spec);

// Throws std::invalid_argument naming the problem (random with more than one layer, a plate
// thinner or narrower than one sphere).
Packing make_packing(const PackingSpec& spec);

// Expected counts without building (the memory estimate): spheres and bonds.
struct PackingCount {
  double particles = 0, bonds = 0, diameter = 0, nx = 0, ny = 0;
  int layers = 1;
};
PackingCount count_packing(const PackingSpec& spec);

}  // namespace icedem
