#include "geometry/packing.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace icedem {
namespace {

// splitmix64 (Steele, Lea and Flood 2014): a small generator whose sequence is the same on
// every platform and library, so a seed names one realisation everywhere.
struct Rng {
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

constexpr double kRandomAreaFraction = 0.80;  // discs' plan area over the plate's
constexpr double kRandomBondGap = 0.05;       // bonded when the gap is below this x mean diameter

// A uniform grid over the plan of the plate for neighbour searches. With a period > 0 the
// plate repeats along x: the columns wrap around, and separations are taken to the nearest
// image (the grid then needs at least three columns, so no column is visited twice).
struct Grid {
  double cell = 1, x0 = 0, y0 = 0, period = 0;
  int nx = 1, ny = 1;
  std::vector<int> start, items;
  void build(const std::vector<Vec3>& pos, double cell_size, double length, double width,
             double period_x = 0) {
    cell = cell_size;
    period = period_x;
    nx = std::max(1, static_cast<int>(std::ceil(length / cell)));
    if (period > 0) nx = std::max(1, static_cast<int>(std::floor(period / cell)));
    ny = std::max(1, static_cast<int>(std::ceil(width / cell)));
    const int n = static_cast<int>(pos.size());
    start.assign(static_cast<size_t>(nx) * ny + 1, 0);
    std::vector<int> of(n);
    for (int k = 0; k < n; ++k) {
      of[k] = index(pos[k]);
      start[of[k] + 1]++;
    }
    for (size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
    items.resize(n);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int k = 0; k < n; ++k) items[fill[of[k]]++] = k;
  }
  int cx(double x) const {
    if (period > 0) {
      const int c = static_cast<int>(std::floor(x / period * nx));
      return ((c % nx) + nx) % nx;
    }
    return std::clamp(static_cast<int>(std::floor(x / cell)), 0, nx - 1);
  }
  int cy(double y) const { return std::clamp(static_cast<int>(std::floor(y / cell)), 0, ny - 1); }
  int index(const Vec3& p) const { return cx(p.x) * ny + cy(p.y); }
  // b - a, to the nearest image along x when periodic.
  Vec3 sep(const Vec3& a, const Vec3& b) const {
    Vec3 d = b - a;
    if (period > 0) d.x -= period * std::round(d.x / period);
    return d;
  }
  // Calls f(j) for every item in the cells around p (3 x 3).
  template <class F>
  void around(const Vec3& p, F&& f) const {
    const int ix = cx(p.x), iy = cy(p.y);
    const bool wrap = period > 0 && nx >= 3;
    const int a0 = wrap ? ix - 1 : std::max(0, ix - 1),
              a1 = wrap ? ix + 1 : std::min(nx - 1, ix + 1);
    for (int a = a0; a <= a1; ++a)
      for (int b = std::max(0, iy - 1); b <= std::min(ny - 1, iy + 1); ++b) {
        const int c = ((a % nx + nx) % nx) * ny + b;
        for (int e = start[c]; e < start[c + 1]; ++e) f(items[e]);
      }
  }
};

// Pairs of spheres whose surfaces are within `gap` (m) of each other, i < j, sorted. The
// grid's cells must be at least the largest diameter plus the gap. `period` > 0: the plate
// repeats along x with it, and pairs across x = 0 are found too.
std::vector<std::pair<int, int>> near_pairs(const Packing& P, double gap, double cell,
                                            double period = 0) {
  Grid g;
  g.build(P.pos, cell, P.length + cell, P.width + cell, period);
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < P.size(); ++i)
    g.around(P.pos[i], [&](int j) {
      if (j <= i) return;
      const double lim = P.radius[i] + P.radius[j] + gap;
      if (norm2(g.sep(P.pos[i], P.pos[j])) <= lim * lim) out.emplace_back(i, j);
    });
  std::sort(out.begin(), out.end());
  return out;
}

void cubic(const PackingSpec& s, Packing& P) {
  const int n = P.layers;
  P.diameter = s.thickness / n;
  const double r = 0.5 * P.diameter, a = P.diameter * s.spacing_ratio;
  P.cell_height = a;
  P.nx = static_cast<int>(std::floor(s.length / a + 1e-9));
  P.ny = static_cast<int>(std::floor(s.width / a + 1e-9));
  P.length = P.nx * a;
  P.width = P.ny * a;
  const long long count = static_cast<long long>(P.nx) * P.ny * n;
  if (count > 200'000'000LL)
    throw std::invalid_argument("ice cover of " + std::to_string(count) +
                                " particles is too large");
  auto index = [&](int ix, int iy, int iz) { return (ix * P.ny + iy) * n + iz; };
  P.pos.resize(count);
  P.radius.assign(count, r);
  P.volume.assign(count, a * a * a);
  for (int ix = 0; ix < P.nx; ++ix)
    for (int iy = 0; iy < P.ny; ++iy)
      for (int iz = 0; iz < n; ++iz)
        P.pos[index(ix, iy, iz)] = {(ix + 0.5) * a, (iy + 0.5) * a, (iz + 0.5) * a};
  // Face neighbours, in lattice order.
  for (int ix = 0; ix < P.nx; ++ix)
    for (int iy = 0; iy < P.ny; ++iy)
      for (int iz = 0; iz < n; ++iz) {
        const int k = index(ix, iy, iz);
        if (iz + 1 < n) P.bonds.emplace_back(k, index(ix, iy, iz + 1));
        if (iy + 1 < P.ny) P.bonds.emplace_back(k, index(ix, iy + 1, iz));
        if (ix + 1 < P.nx) P.bonds.emplace_back(k, index(ix + 1, iy, iz));
        if (ix + 1 == P.nx && s.periodic_x && P.nx >= 3)  // to the next period's first column
          P.bonds.emplace_back(index(0, iy, iz), k);
      }
  if (s.periodic_x) std::sort(P.bonds.begin(), P.bonds.end());
}

void hcp(const PackingSpec& s, Packing& P) {
  const int n = P.layers;
  P.cell_height = s.thickness / n;
  P.diameter = n == 1 ? s.thickness : P.cell_height * std::sqrt(1.5);
  const double d = P.diameter, dy = d * std::sqrt(3.0) / 2;
  P.nx = static_cast<int>(std::floor(s.length / d + 1e-9));
  P.ny = s.width + 1e-9 >= d ? static_cast<int>(std::floor((s.width - d) / dy + 1e-9)) + 1 : 0;
  P.length = P.nx * d;
  P.width = P.ny * dy;
  const long long count = static_cast<long long>(P.nx) * P.ny * n;
  if (count > 200'000'000LL)
    throw std::invalid_argument("ice cover of " + std::to_string(count) +
                                " particles is too large");
  P.pos.resize(count);
  P.radius.assign(count, 0.5 * d);
  P.volume.assign(count, d * dy * P.cell_height);
  // Row iy is shifted by d / 2 when odd; B layers (odd iz) sit over the triangles' centres,
  // (d / 2, dy / 3) from the A sites.
  for (int ix = 0; ix < P.nx; ++ix)
    for (int iy = 0; iy < P.ny; ++iy)
      for (int iz = 0; iz < n; ++iz) {
        const double bx = iz % 2 ? 0.5 * d : 0.0, by = iz % 2 ? dy / 3 : 0.0;
        P.pos[(ix * P.ny + iy) * n + iz] = {(ix + 0.5 + 0.5 * (iy % 2)) * d + bx,
                                            0.5 * d + iy * dy + by, (iz + 0.5) * P.cell_height};
      }
  // Touching neighbours: at distance d, to rounding.
  P.bonds = near_pairs(P, 1e-9 * d, 1.5 * d, s.periodic_x ? P.length : 0.0);
}

void random_packing(const PackingSpec& s, Packing& P) {
  const double rm = 0.5 * s.thickness, sp = s.radius_spread;
  const double rmax = rm * (1 + sp);
  P.diameter = 2 * rm;
  P.cell_height = s.thickness;
  P.length = s.length;
  P.width = s.width;
  if (s.length < 2 * rmax || s.width < 2 * rmax)
    throw std::invalid_argument("the plate is smaller than its largest sphere (diameter " +
                                std::to_string(2 * rmax) + " m)");
  const double mean_r2 = rm * rm * (1 + sp * sp / 3);
  // Stratified: the plate is cut into blocks of about 3 x 3 mean cells, and each block gets its
  // share of discs at uniformly random places within it. The density is then even on the
  // scale of a block, so the pushes below settle in a few sweeps, while within a block the
  // places are random (a block's discs carry no lattice: what order is left has the block's
  // period and an amplitude of exp(-(2 pi)^2 / 12) = 4 %).
  const double cell_area = kPi * mean_r2 / kRandomAreaFraction;
  const double side = 3 * std::sqrt(cell_area);
  const int bx = std::max(1, static_cast<int>(std::round(s.length / side)));
  const int by = std::max(1, static_cast<int>(std::round(s.width / side)));
  const double count =
      std::max(1.0, std::round(kRandomAreaFraction * s.length * s.width / (kPi * mean_r2)));
  if (count > 50'000'000.0)
    throw std::invalid_argument("random cover of " + std::to_string(count) +
                                " particles is too large");
  const int n = static_cast<int>(count);
  // Periodic along x: discs are pushed across x = 0 and x = length as across any other line,
  // and each stays in [0, length) by whole periods.
  const double per = s.periodic_x ? s.length : 0.0;
  if (per > 0 && per < 3 * (2 * rmax + 2 * rm))
    throw std::invalid_argument("a periodic plate must be at least three search cells long (" +
                                std::to_string(3 * (2 * rmax + 2 * rm)) + " m)");
  auto keep_in = [&](Vec3& x, double r) {
    if (per > 0)
      x.x -= per * std::floor(x.x / per);
    else
      x.x = std::clamp(x.x, r, s.length - r);
    x.y = std::clamp(x.y, r, s.width - r);
  };
  Rng rng{s.seed};
  P.radius.resize(n);
  P.pos.resize(n);
  const double wx = s.length / bx, wy = s.width / by;
  const long long blocks = static_cast<long long>(bx) * by;
  for (int k = 0; k < n; ++k) {
    const double r = rm * (1 + sp * (2 * rng.uniform() - 1));
    P.radius[k] = r;
    // Disc k goes to block k * blocks / n: every block gets n / blocks of them, to one.
    const long long b = static_cast<long long>(k) * blocks / n;
    const double x = (static_cast<double>(b / by) + rng.uniform()) * wx,
                 y = (static_cast<double>(b % by) + rng.uniform()) * wy;
    P.pos[k] = {per > 0 ? x : std::clamp(x, r, s.length - r), std::clamp(y, r, s.width - r),
                0.5 * s.thickness};
  }
  // Grow the discs from 0.7 of their radii to their full size in ten steps, and at each step
  // push overlapping pairs apart, each disc by half the overlap along the line of centres,
  // pair after pair in a fixed order (Gauss-Seidel: each push sees the ones before), keeping
  // every disc inside the plate: 20 sweeps a step, then at full size until no overlap exceeds
  // 2 % of the mean radius (a few hundred sweeps).
  std::vector<double> full = P.radius;
  Grid g;
  const int stages = 10;
  for (int stage = 0; stage <= stages; ++stage) {
    const double scale = 0.7 + 0.3 * stage / stages;
    for (int k = 0; k < n; ++k) P.radius[k] = full[k] * scale;
    const int sweeps = stage == stages ? 3000 : 20;
    for (int it = 0; it < sweeps; ++it) {
      if (it % 4 == 0) g.build(P.pos, 2 * rmax + 0.2 * rm, s.length, s.width, per);
      double worst = 0;
      for (int i = 0; i < n; ++i)
        g.around(P.pos[i], [&](int j) {
          if (j <= i) return;
          Vec3 dx = g.sep(P.pos[i], P.pos[j]);
          dx.z = 0;
          const double dist2 = norm2(dx), sum = P.radius[i] + P.radius[j];
          if (dist2 >= sum * sum) return;
          const double dist = std::sqrt(dist2);
          const Vec3 u = dist > 0 ? dx / dist : Vec3{1, 0, 0};
          const double ov = sum - dist;
          worst = std::max(worst, ov);
          for (int k : {i, j}) {
            Vec3& x = P.pos[k];
            const double r = P.radius[k];
            x += u * (k == i ? -0.5 * ov : 0.5 * ov);
            keep_in(x, r);
          }
        });
      if (stage == stages && worst < 0.02 * rm) break;
    }
  }
  // What overlap is left goes by shrinking the pair's radii until they just touch: no pair
  // starts pressed together (the contact would load its bond at t = 0).
  g.build(P.pos, 2 * rmax, s.length, s.width, per);
  for (int i = 0; i < n; ++i)
    g.around(P.pos[i], [&](int j) {
      if (j <= i) return;
      const double dist = norm(g.sep(P.pos[i], P.pos[j])), sum = P.radius[i] + P.radius[j];
      if (dist < sum) {
        const double cut = 0.5 * (sum - dist) * (1 + 1e-9) + 1e-12 * rm;
        P.radius[i] -= cut;
        P.radius[j] -= cut;
      }
    });
  // Order along the plate (columns of one mean diameter, then y), so bonded spheres have
  // near indices (the bond blocks' width).
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const double col = 2 * rm;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const double ca = std::floor(P.pos[a].x / col), cb = std::floor(P.pos[b].x / col);
    if (ca != cb) return ca < cb;
    if (P.pos[a].y != P.pos[b].y) return P.pos[a].y < P.pos[b].y;
    return a < b;
  });
  std::vector<Vec3> pos(n);
  std::vector<double> rad(n);
  for (int k = 0; k < n; ++k) pos[k] = P.pos[order[k]], rad[k] = P.radius[order[k]];
  P.pos.swap(pos);
  P.radius.swap(rad);
  // Bonds where the surfaces are within the gap; a sphere left with fewer than three is tied
  // to its nearest neighbours (within half a mean diameter) so that none rattles loose.
  P.bonds = near_pairs(P, kRandomBondGap * 2 * rm, 2 * rmax + 2 * rm, per);
  std::vector<int> degree(n, 0);
  for (const auto& [i, j] : P.bonds) ++degree[i], ++degree[j];
  g.build(P.pos, 2 * rmax + rm, s.length, s.width, per);
  std::vector<std::pair<int, int>> extra;
  for (int i = 0; i < n; ++i) {
    if (degree[i] >= 3) continue;
    std::vector<std::pair<double, int>> near;
    g.around(P.pos[i], [&](int j) {
      if (j == i) return;
      const double gap = norm(g.sep(P.pos[i], P.pos[j])) - P.radius[i] - P.radius[j];
      if (gap >= kRandomBondGap * 2 * rm && gap < rm) near.emplace_back(gap, j);
    });
    std::sort(near.begin(), near.end());
    for (size_t k = 0; k < near.size() && degree[i] < 3; ++k) {
      const int j = near[k].second;
      extra.emplace_back(std::min(i, j), std::max(i, j));
      ++degree[i], ++degree[j];
    }
  }
  P.bonds.insert(P.bonds.end(), extra.begin(), extra.end());
  std::sort(P.bonds.begin(), P.bonds.end());
  P.bonds.erase(std::unique(P.bonds.begin(), P.bonds.end()), P.bonds.end());
  // The plate's volume shared in proportion to plan area.
  double sum_r2 = 0;
  for (double r : P.radius) sum_r2 += r * r;
  P.volume.resize(n);
  for (int k = 0; k < n; ++k)
    P.volume[k] = s.length * s.width * s.thickness * P.radius[k] * P.radius[k] / sum_r2;
}

// A periodic packing's spheres brought into [0, length) along x by whole periods (hcp's
// shifted rows reach past the end) and put in order along the plate, columns of one diameter,
// then y, then z, so that bonded spheres have near indices (the bond blocks' width) and a
// window that adds the packing strip by strip appends its spheres in order.
void periodic_order(Packing& P) {
  const int n = P.size();
  if (P.length < 6 * P.diameter)
    throw std::invalid_argument("a periodic plate must be at least six sphere diameters long (" +
                                std::to_string(6 * P.diameter) + " m)");
  for (Vec3& x : P.pos) x.x -= P.length * std::floor(x.x / P.length);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const double col = P.diameter;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const double ca = std::floor(P.pos[a].x / col), cb = std::floor(P.pos[b].x / col);
    if (ca != cb) return ca < cb;
    if (P.pos[a].y != P.pos[b].y) return P.pos[a].y < P.pos[b].y;
    return P.pos[a].z < P.pos[b].z;
  });
  std::vector<int> to(n);
  for (int k = 0; k < n; ++k) to[order[k]] = k;
  auto permute = [&](auto& v) {
    auto old = v;
    for (int k = 0; k < n; ++k) v[k] = old[order[k]];
  };
  permute(P.pos), permute(P.radius), permute(P.volume);
  for (auto& [i, j] : P.bonds) {
    const int a = to[i], b = to[j];
    i = std::min(a, b), j = std::max(a, b);
  }
  std::sort(P.bonds.begin(), P.bonds.end());
}

}  // namespace

bool parse_packing(const std::string& name, PackingType* type) {
  if (name == "cubic") return *type = PackingType::kCubic, true;
  if (name == "hcp") return *type = PackingType::kHcp, true;
  if (name == "random") return *type = PackingType::kRandom, true;
  return false;
}

const char* packing_name(PackingType type) {
  switch (type) {
    case PackingType::kCubic:
      return "cubic";
    case PackingType::kHcp:
      return "hcp";
    case PackingType::kRandom:
      return "random";
  }
  return "";
}

int packing_layers(const PackingSpec& s) {
  if (s.type == PackingType::kRandom) return 1;
  if (s.layers >= 1) return s.layers;
  const double ratio = s.thickness / s.diameter;
  return ratio >= 2147483647.0 ? 2147483647 : std::max(1, static_cast<int>(std::lround(ratio)));
}

Packing make_packing(const PackingSpec& s) {
  if (!(s.thickness > 0) || !(s.length > 0) || !(s.width > 0))
    throw std::invalid_argument("the plate must have a positive length, width and thickness");
  if (s.type == PackingType::kRandom && s.layers > 1)
    throw std::invalid_argument(
        "a random packing is one layer through the thickness (ice.layers = 1 or 0)");
  Packing P;
  P.layers = packing_layers(s);
  switch (s.type) {
    case PackingType::kCubic:
      cubic(s, P);
      break;
    case PackingType::kHcp:
      hcp(s, P);
      break;
    case PackingType::kRandom:
      random_packing(s, P);
      break;
  }
  if (s.periodic_x) periodic_order(P);
  return P;
}

PackingCount count_packing(const PackingSpec& s) {
  PackingCount c;
  c.layers = packing_layers(s);
  const double n = c.layers;
  if (s.type == PackingType::kCubic) {
    c.diameter = s.thickness / n;
    const double a = c.diameter * s.spacing_ratio;
    c.nx = std::floor(s.length / a + 1e-9);
    c.ny = std::floor(s.width / a + 1e-9);
    c.particles = c.nx * c.ny * n;
    if (c.particles > 0)
      c.bonds = (c.nx - 1) * c.ny * n + c.nx * (c.ny - 1) * n + c.nx * c.ny * (n - 1);
  } else if (s.type == PackingType::kHcp) {
    c.diameter = c.layers == 1 ? s.thickness : s.thickness / n * std::sqrt(1.5);
    const double dy = c.diameter * std::sqrt(3.0) / 2;
    c.nx = std::floor(s.length / c.diameter + 1e-9);
    c.ny = s.width >= c.diameter ? std::floor((s.width - c.diameter) / dy + 1e-9) + 1 : 0;
    c.particles = c.nx * c.ny * n;
    c.bonds = 3 * c.particles +
              3 * c.nx * c.ny * (n - 1);  // in plane 3 per sphere, 3 per sphere between layers
  } else {
    c.diameter = s.thickness;
    const double rm = 0.5 * s.thickness,
                 mean_r2 = rm * rm * (1 + s.radius_spread * s.radius_spread / 3);
    c.particles =
        std::max(1.0, std::round(kRandomAreaFraction * s.length * s.width / (kPi * mean_r2)));
    c.bonds = 2.1 * c.particles;  // measured: 2.08 per sphere (a mean of 4.2 bonded neighbours)
  }
  return c;
}

}  // namespace icedem
