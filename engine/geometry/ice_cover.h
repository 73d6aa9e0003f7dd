// The level ice cover: spheres on a simple cubic lattice, whole layers through the
// thickness, floating at hydrostatic equilibrium, with a parallel bond between each pair of
// face neighbours (6 per interior sphere).
#pragma once
#include "core/params.h"
#include <utility>
#include <vector>

#include "core/state.h"

namespace icedem {

struct IceCover {
  int nx = 0, ny = 0, layers = 0;  // lattice counts along x, y, z
  double diameter = 0;             // m, actual sphere diameter = thickness / layers
  double z_bottom = 0;             // m, z of the cover's underside
};

// Layers through the thickness: ice.layers when set, else round(h / d) clamped to >= 1.
// The sphere diameter is then h / layers. build_ice_cover and the memory estimate share it.
int lattice_layers(const IceParams& ice);

// Fills `particles` (positions, radii, masses, flags) and `bonds` (end points, geometry,
// stiffness) from the scene. Boundary flags follow params.boundary.
IceCover build_ice_cover(const Params& params, Particles& particles, Bonds& bonds);

// Parallel bonds between the given particle pairs, with the geometry and stiffness of
// build_ice_cover's bonds (bond radius lambda min(ri, rj), k_n = E_b / L0).
Bonds make_bonds(const Particles& particles, const std::vector<std::pair<int, int>>& pairs, const BondParams& bp);

// Sets radius, mass and moment of inertia of particle k for density rho (kg/m^3).
void set_sphere(Particles& particles, int k, const Vec3& position, double radius, double density);

// Submerged volume of a sphere of radius r whose centre is at height z above the water
// line: a spherical cap, 0 for z >= r, 4/3 pi r^3 for z <= -r (validation.md).
double submerged_volume(double r, double z);

// Potential energy of the buoyancy force (J per unit rho_w g): integral of the submerged
// volume as the sphere is pushed from above the water to height z.
double buoyancy_potential(double r, double z);

}  // namespace icedem
