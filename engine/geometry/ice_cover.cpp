#include "geometry/ice_cover.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>

namespace icedem {

int lattice_layers(const IceParams& ice) {
  if (ice.layers >= 1) return static_cast<int>(std::min(ice.layers, 2147483647.0));
  const double ratio = ice.thickness / ice.particle_diameter;
  return ratio >= 2147483647.0 ? INT_MAX : std::max(1, static_cast<int>(std::lround(ratio)));
}

double submerged_volume(double r, double z) {
  const double h = std::clamp(r - z, 0.0, 2 * r);  // depth of the cap below the water line
  return kPi * h * h * (3 * r - h) / 3.0;
}

double buoyancy_potential(double r, double z) {
  const double h = r - z;
  if (h <= 0) return 0;
  const double hc = std::min(h, 2 * r);
  double u = kPi * (r * hc * hc * hc / 3.0 - hc * hc * hc * hc / 12.0);
  if (h > 2 * r) u += 4.0 / 3.0 * kPi * r * r * r * (h - 2 * r);
  return u;
}

Bonds make_bonds(const Particles& P, const std::vector<std::pair<int, int>>& pairs, const BondParams& bp) {
  Bonds B;
  B.resize(static_cast<int>(pairs.size()));
  for (size_t b = 0; b < pairs.size(); ++b) {
    const int i = std::min(pairs[b].first, pairs[b].second), j = std::max(pairs[b].first, pairs[b].second);
    B.i[b] = i;
    B.j[b] = j;
    B.length0[b] = norm(P.pos[j] - P.pos[i]);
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
  P.mass[k] = rho * 4.0 / 3.0 * kPi * r * r * r;
  P.inertia[k] = 0.4 * P.mass[k] * r * r;
}

IceCover build_ice_cover(const Params& p, Particles& P, Bonds& B) {
  IceCover c;
  c.layers = lattice_layers(p.ice);
  // Spheres of diameter h / layers; the lattice spacing d is that times ice.spacing_ratio
  // (1 by default: neighbours just touch; below 1 they start overlapping).
  c.diameter = p.ice.thickness / c.layers;
  const double r = 0.5 * c.diameter, d = c.diameter * p.ice.spacing_ratio;
  c.nx = static_cast<int>(std::floor(p.ice.length / d + 1e-9));
  c.ny = static_cast<int>(std::floor(p.ice.width / d + 1e-9));
  const long long n = static_cast<long long>(c.nx) * c.ny * c.layers;
  if (n > 200'000'000LL) throw std::runtime_error("ice cover of " + std::to_string(n) + " particles is too large");

  // Hydrostatic equilibrium of one column: weight = buoyancy (bisection on the bottom z).
  const double rho_i = p.ice.density, rho_w = p.water.density;
  const double v_sphere = 4.0 / 3.0 * kPi * r * r * r;
  double z_bottom = -p.ice.thickness;
  if (p.water.enabled && rho_i < rho_w) {
    double lo = -p.ice.thickness - d, hi = 0.0;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      double buoy = 0;
      for (int k = 0; k < c.layers; ++k)
        buoy += submerged_volume(r, mid + (k + 0.5) * d - p.water.level);
      (rho_w * buoy > rho_i * c.layers * v_sphere ? lo : hi) = mid;
    }
    z_bottom = 0.5 * (lo + hi);
  } else if (p.water.enabled) {
    z_bottom = p.water.level - p.ice.thickness;  // heavier than water: it will sink
  } else {
    z_bottom = p.water.level - p.ice.thickness;
  }
  c.z_bottom = z_bottom;

  P.resize(static_cast<int>(n));
  const double mass = rho_i * v_sphere;
  const double band = std::max(p.boundary.width, d);  // centres nearer than this to an edge
  const double y0 = p.ship.y_offset - 0.5 * p.ice.width;
  auto index = [&](int ix, int iy, int iz) { return (ix * c.ny + iy) * c.layers + iz; };
  for (int ix = 0; ix < c.nx; ++ix)
    for (int iy = 0; iy < c.ny; ++iy)
      for (int iz = 0; iz < c.layers; ++iz) {
        const int k = index(ix, iy, iz);
        const Vec3 x{p.ice.start_x + (ix + 0.5) * d, y0 + (iy + 0.5) * d, z_bottom + (iz + 0.5) * d};
        P.pos[k] = x;
        P.anchor[k] = x;
        P.radius[k] = r;
        const double mk = ((ix + iy + iz) % 2 == 1) ? mass * p.ice.mass_ratio : mass;
        P.mass[k] = mk;
        P.inertia[k] = 0.4 * mk * r * r;
        const double to_far = p.ice.start_x + c.nx * d - x.x;
        const double to_side = std::min(x.y - y0, y0 + c.ny * d - x.y);
        if (p.boundary.enabled && (to_far < band || to_side < band)) P.flags[k] |= kBoundary;
      }

  // Bonds between face neighbours, i < j, in lattice order.
  const bool make_bonds = p.bond.enabled && p.bond.strength > 0 && p.bond.shear_strength > 0;
  int nb = 0;
  if (make_bonds)
    nb = (c.nx - 1) * c.ny * c.layers + c.nx * (c.ny - 1) * c.layers + c.nx * c.ny * (c.layers - 1);
  B.resize(nb);
  int b = 0;
  auto add = [&](int i, int j) {
    B.i[b] = i;
    B.j[b] = j;
    B.length0[b] = norm(P.pos[j] - P.pos[i]);
    B.radius[b] = p.bond.radius_ratio * std::min(P.radius[i], P.radius[j]);
    B.kn[b] = p.bond.modulus / B.length0[b];
    B.ks[b] = p.bond.shear_ratio * B.kn[b];
    ++b;
  };
  if (make_bonds)
    for (int ix = 0; ix < c.nx; ++ix)
      for (int iy = 0; iy < c.ny; ++iy)
        for (int iz = 0; iz < c.layers; ++iz) {
          const int k = index(ix, iy, iz);
          if (iz + 1 < c.layers) add(k, index(ix, iy, iz + 1));
          if (iy + 1 < c.ny) add(k, index(ix, iy + 1, iz));
          if (ix + 1 < c.nx) add(k, index(ix + 1, iy, iz));
        }
  return c;
}

}  // namespace icedem
