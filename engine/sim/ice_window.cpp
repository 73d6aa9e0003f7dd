#include "sim/ice_window.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace icedem {

int window_copy(const IceTile& T, const Particles& P, int i) {
  const int k = P.tile[i];
  return static_cast<int>(std::lround((P.anchor[i].x - T.pos[k].x) / T.period));
}

int keep_ahead_of(const Particles& P, double cut, std::vector<int32_t>& new_index) {
  const int n = P.size();
  new_index.assign(n, -1);
  int kept = 0;
  for (int k = 0; k < n; ++k)
    if (P.pos[k].x >= cut) new_index[k] = kept++;
  return kept;
}

int grow_front(const IceTile& T, WindowState& w, Particles& P, Bonds& B, double front,
               bool boundary, std::vector<int32_t>& leave) {
  const int nt = T.size(), n0 = P.size();
  const double L = T.period;
  // A sphere's cover coordinate: the same expression everywhere, so each copy of each tile
  // sphere falls in exactly one strip.
  auto coord = [&](int k, int c) { return static_cast<double>(c) * L + T.u[k]; };
  // Held by the far band: centres within the band of the front, the row at exactly the
  // band's depth included (a strip's end can fall on a lattice column, whose cell then ends
  // half a spacing short of the front: without it no row would be held there).
  auto in_band = [&](double s) { return s >= front - T.band - 1e-9 * L; };
  // The new spheres, copy by copy in tile order (along x): appended in order.
  std::vector<std::pair<int32_t, int32_t>> fresh;  // (tile sphere, copy)
  const int c0 = static_cast<int>(std::floor(w.front / L)) - 1,
            c1 = static_cast<int>(std::floor(front / L)) + 1;
  for (int c = std::max(c0, 0); c <= c1; ++c)
    for (int k = 0; k < nt; ++k) {
      const double s = coord(k, c);
      if (s >= w.front && s < front) fresh.emplace_back(k, c);
    }
  const int added = static_cast<int>(fresh.size());
  P.grow(n0 + added);
  for (int a = 0; a < added; ++a) {
    const auto [k, c] = fresh[a];
    const int i = n0 + a;
    P.pos[i] = P.anchor[i] = T.pos[k] + Vec3{static_cast<double>(c) * L, 0, 0};
    P.radius[i] = T.radius[k], P.mass[i] = T.mass[k], P.inertia[i] = T.inertia[k];
    P.volume[i] = T.volume[k], P.cell_height[i] = T.cell_height[k];
    P.tile[i] = k;
    if (boundary && (T.side[k] || in_band(coord(k, c)))) P.flags[i] |= kBoundary;
  }
  // The far band's spheres that the new front leaves inside the cover.
  leave.clear();
  for (int i = 0; i < n0; ++i) {
    if (!(P.flags[i] & kBoundary) || T.side[P.tile[i]]) continue;
    if (!in_band(coord(P.tile[i], window_copy(T, P, i)))) leave.push_back(i);
  }
  // Bonds: each new sphere's pairs of the tile, to the spheres of the front and to the new
  // ones, found by (copy, tile sphere) among those within the pairs' reach of the old front.
  std::vector<std::pair<int64_t, int32_t>> near;  // (copy * nt + tile sphere, index)
  for (int i = 0; i < n0 + added; ++i) {
    const int k = P.tile[i], c = i < n0 ? window_copy(T, P, i) : fresh[i - n0].second;
    if (i >= n0 || coord(k, c) >= w.front - T.reach)
      near.emplace_back(static_cast<int64_t>(c) * nt + k, i);
  }
  std::sort(near.begin(), near.end());
  auto find = [&](int k, int c) {
    const int64_t key = static_cast<int64_t>(c) * nt + k;
    auto it = std::lower_bound(near.begin(), near.end(), std::make_pair(key, int32_t{-1}));
    return it != near.end() && it->first == key ? it->second : -1;
  };
  const int nb0 = B.size();
  std::vector<std::pair<int32_t, int32_t>> ends;
  std::vector<uint32_t> types;
  for (int a = 0; a < added; ++a) {
    const auto [k, c] = fresh[a];
    const int p = n0 + a;
    for (int e = T.pairs_of.start[k]; e < T.pairs_of.start[k + 1]; ++e) {
      const int t = T.pairs_of.bond[e], other = T.bi[t] == k ? T.bj[t] : T.bi[t];
      // A wrapping pair's end of lower x is in the next period.
      const int c_other = !T.wraps[t] ? c : (T.u[k] > T.u[other] ? c + 1 : c - 1);
      const int q = find(other, c_other);
      if (q < 0 || (q >= n0 && q < p)) continue;  // not there yet, or made from q's side
      ends.emplace_back(std::min(p, q), std::max(p, q));
      types.push_back(T.type[t]);
    }
  }
  B.grow(nb0 + static_cast<int>(ends.size()));
  for (size_t b = 0; b < ends.size(); ++b) {
    B.i[nb0 + b] = ends[b].first, B.j[nb0 + b] = ends[b].second;
    B.type[nb0 + b] = types[b];
  }
  w.front = front;
  w.spheres_added += added;
  w.bonds_added += static_cast<long long>(ends.size());
  return added;
}

}  // namespace icedem
