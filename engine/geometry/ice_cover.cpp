#include "geometry/ice_cover.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>

#include "geometry/packing.h"

namespace icedem {

Bonds make_bonds(const Particles& P, const std::vector<std::pair<int, int>>& pairs,
                 const BondParams& bp, double period_x) {
  Bonds B;
  B.resize(static_cast<int>(pairs.size()));
  for (size_t b = 0; b < pairs.size(); ++b) {
    const int i = std::min(pairs[b].first, pairs[b].second),
              j = std::max(pairs[b].first, pairs[b].second);
    B.i[b] = i;
    B.j[b] = j;
    Vec3 d = P.pos[j] - P.pos[i];
    if (period_x > 0) d.x -= period_x * std::round(d.x / period_x);  // the nearest image
    B.length0[b] = norm(d);
    B.radius[b] = bp.radius_ratio * std::min(P.radius[i], P.radius[j]);
    B.kn[b] = bp.modulus / B.length0[b];
    B.ks[b] = bp.shear_ratio * B.kn[b];
  }
  return B;
}

void set_sphere(Particles& P, int k, const Vec3& x, double r, double rho) {
  P.pos[k] = x;
  P.anchor[k] = x;
  P.radius[k] = r;
  P.volume[k] = 4.0 / 3.0 * kPi * r * r * r;
  P.cell_height[k] = 0;
  P.mass[k] = rho * P.volume[k];
  P.inertia[k] = 0.4 * P.mass[k] * r * r;
}

PackingSpec packing_spec(const IceParams& ice) {
  PackingSpec s;
  if (!parse_packing(ice.packing, &s.type))
    throw std::runtime_error("key 'ice.packing' = \"" + ice.packing +
                             "\": expected cubic, hcp or random");
  s.length = ice.length;
  s.width = ice.width;
  s.thickness = ice.thickness;
  s.diameter = ice.particle_diameter;
  s.layers = static_cast<int>(std::min(ice.layers, 2147483647.0));
  s.spacing_ratio = ice.spacing_ratio;
  s.radius_spread = ice.radius_spread;
  s.seed = static_cast<uint64_t>(ice.seed);
  return s;
}

int lattice_layers(const IceParams& ice) {
  return packing_layers(packing_spec(ice));
}

IceCover build_ice_cover(const Params& p, Particles& P, Bonds& B, IceTile* tile) {
  Packing pk;
  try {
    PackingSpec spec = packing_spec(p.ice);
    spec.periodic_x = tile != nullptr;
    pk = make_packing(spec);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("ice cover (ice.packing = ") + p.ice.packing +
                             "): " + e.what());
  }
  IceCover c;
  c.layers = pk.layers;
  c.diameter = pk.diameter;
  c.nx = pk.nx;
  c.ny = pk.ny;
  c.length = pk.length;
  c.width = pk.width;
  c.cell_height = pk.cell_height;
  const double h = pk.cell_height * pk.layers;  // the plate the cells fill

  // Hydrostatic equilibrium: each sphere's buoyancy follows the immersed part of its cell, and
  // the cells fill the plate, so the cover floats as the solid plate does, with its underside
  // rho_i / rho_w h below the water line (validation.md: Hydrostatics).
  const double rho_i = p.ice.density, rho_w = p.water.density;
  c.z_bottom = p.water.level - (p.water.enabled && rho_i < rho_w ? rho_i / rho_w : 1.0) * h;

  const int n = pk.size();
  P.resize(n);
  const double band =
      std::max(p.boundary.width, pk.diameter);  // centres nearer than this to an edge
  const double x0 = p.ice.start_x, y0 = p.ship.y_offset - 0.5 * pk.width;
  for (int k = 0; k < n; ++k) {
    const Vec3 x{x0 + pk.pos[k].x, y0 + pk.pos[k].y, c.z_bottom + pk.pos[k].z};
    P.pos[k] = x;
    P.anchor[k] = x;
    const double r = pk.radius[k];
    P.radius[k] = r;
    P.volume[k] = pk.volume[k];
    P.cell_height[k] = pk.cell_height;
    // ice.mass_ratio: a checkerboard of heavier cells on the lattices (mass contrast tests).
    const bool odd = c.nx > 0 && (k / (c.layers * std::max(c.ny, 1)) +
                                  (k / c.layers) % std::max(c.ny, 1) + k % c.layers) %
                                         2 ==
                                     1;
    const double mk = rho_i * pk.volume[k] * (odd ? p.ice.mass_ratio : 1.0);
    P.mass[k] = mk;
    P.inertia[k] = 0.4 * mk * r * r;
    const double to_far = pk.length - pk.pos[k].x;
    const double to_side = std::min(pk.pos[k].y, pk.width - pk.pos[k].y);
    if (p.boundary.enabled && (to_far < band || to_side < band)) P.flags[k] |= kBoundary;
  }

  // Bonds between the packing's bonded pairs (none when bonds are off or have no strength).
  const bool bonded = p.bond.enabled && p.bond.strength > 0 && p.bond.shear_strength > 0;
  if (!tile) {
    B = bonded ? make_bonds(P, pk.bonds, p.bond) : Bonds{};
    return c;
  }
  // The moving window: the period, and copy 0 without the pairs that wrap into copy 1.
  IceTile& T = *tile;
  T.pos = P.pos, T.radius = P.radius, T.mass = P.mass, T.inertia = P.inertia;
  T.volume = P.volume, T.cell_height = P.cell_height;
  T.u.resize(n), T.side.assign(n, 0);
  for (int k = 0; k < n; ++k) {
    T.u[k] = pk.pos[k].x;
    T.side[k] = p.boundary.enabled && std::min(pk.pos[k].y, pk.width - pk.pos[k].y) < band;
  }
  T.period = pk.length, T.band = band;
  std::vector<std::pair<int, int>> pairs = bonded ? pk.bonds : std::vector<std::pair<int, int>>{};
  const int ntb = static_cast<int>(pairs.size());
  T.bi.resize(ntb), T.bj.resize(ntb), T.wraps.resize(ntb);
  std::vector<std::pair<int, int>> inside;
  std::vector<uint32_t> inside_pair;
  double longest = 0;
  for (int t = 0; t < ntb; ++t) {
    T.bi[t] = pairs[t].first, T.bj[t] = pairs[t].second, T.wraps[t] = pk.wraps(pairs[t]);
    if (!T.wraps[t]) inside.push_back(pairs[t]), inside_pair.push_back(static_cast<uint32_t>(t));
  }
  // The pairs' creation parameters, a wrapping pair's length taken across the period's end.
  T.creation = make_bonds(P, pairs, p.bond, T.period);
  for (int t = 0; t < ntb; ++t) longest = std::max(longest, T.creation.length0[t]);
  double dmax = 0;
  for (double r : P.radius) dmax = std::max(dmax, 2 * r);
  T.reach = std::max(longest, dmax) + dmax;
  T.pairs_of.build(T.bi, T.bj, n);
  B = bonded ? make_bonds(P, inside, p.bond) : Bonds{};
  for (size_t b = 0; b < inside_pair.size(); ++b) B.type[b] = inside_pair[b];
  P.tile.resize(n);
  for (int k = 0; k < n; ++k) P.tile[k] = k;
  return c;
}

}  // namespace icedem
