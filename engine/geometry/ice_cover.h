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

// The packing the scene's ice.* keys describe. Throws std::runtime_error naming ice.packing
// when it is not one of cubic, hcp, random.
PackingSpec packing_spec(const IceParams& ice);

// Layers through the thickness (packing_layers). build_ice_cover and the memory estimate share it.
int lattice_layers(const IceParams& ice);

// Fills `particles` (positions, radii, masses, flags) and `bonds` (end points, geometry,
// stiffness) from the scene. Boundary flags follow params.boundary.
IceCover build_ice_cover(const Params& params, Particles& particles, Bonds& bonds);

// Parallel bonds between the given particle pairs, with the geometry and stiffness of
// build_ice_cover's bonds (bond radius lambda min(ri, rj), k_n = E_b / L0).
Bonds make_bonds(const Particles& particles, const std::vector<std::pair<int, int>>& pairs,
                 const BondParams& bp);

// Sets radius, mass and moment of inertia of particle k for density rho (kg/m^3).
void set_sphere(Particles& particles, int k, const Vec3& position, double radius, double density);

}  // namespace icedem
