// The level ice cover: spheres in the packing ice.packing names (geometry/packing.h), whole
// layers through the thickness, each carrying the mass of the solid plate's cell it stands
// for, floating at the solid plate's hydrostatic equilibrium, with a parallel bond between each
// bonded pair of the packing.
#pragma once
#include <utility>
#include <vector>
#include "core/params.h"

#include "core/state.h"
#include "geometry/packing.h"

namespace icedem {

struct IceCover {
  int nx = 0, ny = 0, layers = 0;  // lattice counts along x, y (0 for random), layers through z
  double diameter = 0;             // m, sphere diameter (random: the mean)
  double z_bottom = 0;             // m, z of the cover's underside
  double length = 0, width = 0;    // m, plan extent of the cells
  double cell_height = 0;          // m, thickness / layers
};

// One period of a periodic cover (window.enabled; sim/ice_window.h): the source of the level
// ice the moving window adds at its front. Copy c of tile sphere k sits at pos[k] + (c period,
// 0, 0); its cover coordinate c period + u[k] (m from the near edge of copy 0) says which strip
// it belongs to.
// (a table of type, name, meaning (unit) and length: kept as aligned by hand)
// clang-format off
struct IceTile {
  std::vector<Vec3> pos;          // copy 0's centre, world frame (m)                nt
  std::vector<double> u;          // x within the period, [0, period) (m)           nt
  std::vector<double> radius;     // m                                              nt
  std::vector<double> mass;       // kg                                             nt
  std::vector<double> inertia;    // kg m^2                                         nt
  std::vector<double> volume;     // m^3, the plate's cell it stands for            nt
  std::vector<double> cell_height;// m                                              nt
  std::vector<uint8_t> side;      // 1: within the resisting band of a side         nt
  std::vector<int32_t> bi, bj;    // bonded pairs of the period, bi < bj            ntb
  std::vector<uint8_t> wraps;     // 1: the pair joins the period's end to the next's start ntb
  std::vector<uint32_t> type;     // the pair's bond type (set by the simulation)   ntb
  std::vector<BondType> types;    // the bond types of every pair
  Bonds creation;                 // the pairs' creation parameters, until the types are made
  BondsOf pairs_of;               // each tile sphere's pairs (core/state.h)   nt + 1, 2 ntb
  double period = 0;              // m, along x
  double band = 0;                // m, depth of the resisting band
  double reach = 0;               // m, the longest bond's centre distance plus a margin
  int size() const { return static_cast<int>(pos.size()); }
};
// clang-format on

// The packing the scene's ice.* keys describe. Throws std::runtime_error naming ice.packing
// when it is not one of cubic, hcp, random.
PackingSpec packing_spec(const IceParams& ice);

// Layers through the thickness (packing_layers). build_ice_cover and the memory estimate share it.
int lattice_layers(const IceParams& ice);

// Fills `particles` (positions, radii, masses, flags) and `bonds` (end points, geometry,
// stiffness) from the scene. Boundary flags follow params.boundary. With `tile` (the moving
// window) the packing is periodic along x, the cover is its copy 0 without the wrapping
// pairs, each sphere's `tile` entry is its index, each bond's `type` names its pair of the
// tile (the simulation turns that into the pair's type), and `tile` receives the period.
IceCover build_ice_cover(const Params& params, Particles& particles, Bonds& bonds,
                         IceTile* tile = nullptr);

// Parallel bonds between the given particle pairs, with the geometry and stiffness of
// build_ice_cover's bonds (bond radius lambda min(ri, rj), k_n = E_b / L0). With period_x > 0
// (m) the packing is periodic along x, and a pair's length is taken to the nearest image, as
// for a pair that wraps across the period's ends.
Bonds make_bonds(const Particles& particles, const std::vector<std::pair<int, int>>& pairs,
                 const BondParams& bp, double period_x = 0);

// Sets radius, mass and moment of inertia of particle k for density rho (kg/m^3).
void set_sphere(Particles& particles, int k, const Vec3& position, double radius, double density);

}  // namespace icedem
