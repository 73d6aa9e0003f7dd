#include "search/pair_list.h"

#include <algorithm>
#include <cmath>

namespace icedem {

bool pair_list_stale(const Particles& P, const PairList& L, const SphereSet* moved) {
  const int n = P.size();
  if (static_cast<int>(L.pos_at_build.size()) != n) return true;
  const SphereSet set = moved ? *moved : SphereSet{};
  const double lim2 = 0.25 * L.skin * L.skin;
  int stale = 0;
  const int count = set.size(n);
#pragma omp parallel for schedule(static) reduction(| : stale)
  for (int k = 0; k < count; ++k) {
    const int i = set[k];
    if (!(norm2(P.pos[i] - L.pos_at_build[i]) <= lim2)) stale |= 1;  // NaN counts as moved
  }
  return stale != 0;
}

void remap_pair_list(PairList& L, const std::vector<int32_t>& new_index, int n_new) {
  const int np0 = L.size();
  int np = 0;
  for (int q = 0; q < np0; ++q) {
    const int i = new_index.empty() ? L.i[q] : new_index[L.i[q]],
              j = new_index.empty() ? L.j[q] : new_index[L.j[q]];
    if (i < 0 || j < 0) continue;
    L.i[np] = i, L.j[np] = j, L.shear[np] = L.shear[q];
    L.f_on_i[np] = L.f_on_i[q], L.lever_torque[np] = L.lever_torque[q];
    ++np;
  }
  L.i.resize(np), L.j.resize(np), L.shear.resize(np), L.f_on_i.resize(np);
  L.lever_torque.resize(np);
  L.start.assign(static_cast<size_t>(n_new) + 1, 0);
  for (int q = 0; q < np; ++q) ++L.start[L.i[q] + 1];
  for (int k = 0; k < n_new; ++k) L.start[k + 1] += L.start[k];
  L.pos_at_build.clear();  // stale: the next pair_list_stale asks for a build
}

void build_pair_list(const Particles& P, PairList& L, CellGrid& g) {
  const int n = P.size();
  L.builds++;
  double rmax = 0;
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (int k = 0; k < n; ++k) {
    rmax = std::max(rmax, P.radius[k]);
    const Vec3& x = P.pos[k];
    if (!finite(x)) continue;
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  if (n == 0 || !(lo.x <= hi.x)) lo = hi = Vec3{};
  // A diverging run can fling particles to absurd places; the grid spans at most 1e6 m.
  for (int a = 0; a < 3; ++a) {
    double& l = a == 0 ? lo.x : (a == 1 ? lo.y : lo.z);
    double& u = a == 0 ? hi.x : (a == 1 ? hi.y : hi.z);
    l = std::max(l, -1e6);
    u = std::min(u, 1e6);
    if (!(l <= u)) l = u = 0;
  }
  // Cells of at least the largest cutoff; widened if a stray particle stretches the box.
  double h = 2 * rmax + L.skin;
  long long dims[3];
  for (;;) {
    double cells = 1;  // in double: the product of three large counts overflows an integer
    for (int a = 0; a < 3; ++a) cells *= std::floor((hi[a] - lo[a]) / h) + 1;
    if (cells > 4.0 * n + 64) {
      h *= 1.5;
      continue;
    }
    for (int a = 0; a < 3; ++a) dims[a] = static_cast<long long>((hi[a] - lo[a]) / h) + 1;
    if (dims[0] * dims[1] * dims[2] <= 4LL * n + 64) break;
    h *= 1.5;
  }
  const long long ncell = dims[0] * dims[1] * dims[2];
  auto cell_coord = [&](const Vec3& x, int a) {
    const double c = std::floor((x[a] - lo[a]) / h);
    if (!(c >= 0)) return 0LL;  // also NaN
    return static_cast<long long>(std::clamp(c, 0.0, static_cast<double>(dims[a] - 1)));
  };
  g.cell_of.resize(n);
  g.cell_start.assign(ncell + 1, 0);
  for (int k = 0; k < n; ++k) {
    const Vec3& x = P.pos[k];
    const long long c =
        (cell_coord(x, 0) * dims[1] + cell_coord(x, 1)) * dims[2] + cell_coord(x, 2);
    g.cell_of[k] = static_cast<int32_t>(c);
    g.cell_start[c + 1]++;
  }
  for (long long c = 0; c < ncell; ++c) g.cell_start[c + 1] += g.cell_start[c];
  g.cell_items.resize(n);
  {
    std::vector<int32_t>& fill = g.count;  // reused as a cursor per cell below
    fill.assign(ncell, 0);
    for (int k = 0; k < n; ++k) {
      const int c = g.cell_of[k];
      g.cell_items[g.cell_start[c] + fill[c]++] = k;
    }
  }

  // Visits every j > i within the cutoff, in a fixed order (cells, then items).
  auto for_neighbours = [&](int i, auto&& fn) {
    const Vec3& xi = P.pos[i];
    const long long cx = cell_coord(xi, 0), cy = cell_coord(xi, 1), cz = cell_coord(xi, 2);
    for (long long ax = std::max(0LL, cx - 1); ax <= std::min(dims[0] - 1, cx + 1); ++ax)
      for (long long ay = std::max(0LL, cy - 1); ay <= std::min(dims[1] - 1, cy + 1); ++ay)
        for (long long az = std::max(0LL, cz - 1); az <= std::min(dims[2] - 1, cz + 1); ++az) {
          const long long c = (ax * dims[1] + ay) * dims[2] + az;
          for (int s = g.cell_start[c]; s < g.cell_start[c + 1]; ++s) {
            const int j = g.cell_items[s];
            if (j <= i) continue;
            const double cut = P.radius[i] + P.radius[j] + L.skin;
            if (norm2(P.pos[j] - xi) < cut * cut) fn(j);
          }
        }
  };
  std::vector<int32_t>& counts = g.offsets;
  counts.assign(n + 1, 0);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    int c = 0;
    for_neighbours(i, [&](int) { ++c; });
    counts[i + 1] = c;
  }
  for (int i = 0; i < n; ++i) counts[i + 1] += counts[i];
  const int np = counts[n];
  g.new_i.resize(np);
  g.new_j.resize(np);
  g.new_shear.resize(np);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    int s = counts[i];
    for_neighbours(i, [&](int j) { g.new_j[s++] = j; });
    std::sort(g.new_j.begin() + counts[i], g.new_j.begin() + counts[i + 1]);
    const bool had = static_cast<int>(L.start.size()) == n + 1;
    for (int p = counts[i]; p < counts[i + 1]; ++p) {
      const int j = g.new_j[p];
      g.new_i[p] = i;
      // Shear history from the previous list.
      Vec3 shear{};
      if (had) {
        auto first = L.j.begin() + L.start[i], last = L.j.begin() + L.start[i + 1];
        auto it = std::lower_bound(first, last, j);
        if (it != last && *it == j) shear = L.shear[it - L.j.begin()];
      }
      g.new_shear[p] = shear;
    }
  }
  L.i.swap(g.new_i);
  L.j.swap(g.new_j);
  L.shear.swap(g.new_shear);
  L.start.assign(counts.begin(), counts.end());
  L.f_on_i.resize(np);
  L.lever_torque.resize(np);
  L.pos_at_build = P.pos;

  // Incidence for the gather: pairs where p is first, then pairs where p is second.
  Incidence& inc = L.incidence;
  inc.start.assign(n + 1, 0);
  for (int p = 0; p < np; ++p) {
    inc.start[L.i[p] + 1]++;
    inc.start[L.j[p] + 1]++;
  }
  for (int k = 0; k < n; ++k) inc.start[k + 1] += inc.start[k];
  inc.item.resize(2 * np);
  inc.first.resize(2 * np);
  g.count.assign(n, 0);
  for (int p = 0; p < np; ++p) {
    const int a = L.i[p];
    const int s = inc.start[a] + g.count[a]++;
    inc.item[s] = p;
    inc.first[s] = 1;
  }
  for (int p = 0; p < np; ++p) {
    const int b = L.j[p];
    const int s = inc.start[b] + g.count[b]++;
    inc.item[s] = p;
    inc.first[s] = 0;
  }
}

}  // namespace icedem
