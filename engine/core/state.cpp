#include "core/state.h"

namespace icedem {

void Particles::resize(int n) {
  pos.assign(n, {});
  vel.assign(n, {});
  omega.assign(n, {});
  force.assign(n, {});
  torque.assign(n, {});
  radius.assign(n, 0);
  mass.assign(n, 0);
  inertia.assign(n, 0);
  volume.assign(n, 0);
  cell_height.assign(n, 0);
  anchor.assign(n, {});
  flags.assign(n, 0);
  broken.assign(n, 0);
  damage.assign(n, 0);
  stress.assign(n, 0);
  crushed.clear();  // sized by the simulation when the hull crushes ice
  tile.clear();     // sized by the moving window
}

// Exactly to the new size: a vector's own growth would double its room at each overflow.
template <class V>
void grow_exactly(V& v, size_t size) {
  if (size > v.capacity()) v.reserve(size);
  v.resize(size);
}

void Particles::grow(int n_new) {
  const size_t n = pos.size();
  for_each_array([&](auto& v) {
    if (v.size() == n) grow_exactly(v, static_cast<size_t>(n_new));
  });
}

void Bonds::grow(int nb_new) {
  const size_t nb = i.size();
  for_each_array([&](auto& v) {
    if (v.size() == nb) grow_exactly(v, static_cast<size_t>(nb_new));
  });
  for (size_t b = nb; b < static_cast<size_t>(nb_new); ++b) {
    state[b] = kIntact;
    energy0[b] = -1;
    break_time[b] = -1;
    break_mode[b] = kTensile;
  }
}

void remove_particles(Particles& P, Bonds& B, const std::vector<int32_t>& new_index, int kept,
                      bool trim) {
  // Compact in place (new_index[k] <= k, so a forward pass never overwrites what it has yet
  // to read), then trim each array: a copy of the whole state would double the memory a
  // large cover needs. Trimming reallocates one array at a time.
  auto compact = [trim](auto& v, const std::vector<int32_t>& to, int count) {
    if (v.size() != to.size()) return;  // an array not in use
    for (size_t k = 0; k < to.size(); ++k)
      if (to[k] >= 0) v[to[k]] = v[k];
    v.resize(count);
    if (trim) v.shrink_to_fit();
  };
  P.for_each_array([&](auto& v) { compact(v, new_index, kept); });
  // A bond stays if both its spheres do; its ends are renumbered.
  const int nb0 = B.size();
  std::vector<int32_t> bond_to(nb0, -1);
  int nb = 0;
  for (int b = 0; b < nb0; ++b)
    if (new_index[B.i[b]] >= 0 && new_index[B.j[b]] >= 0) bond_to[b] = nb++;
  for (int b = 0; b < nb0; ++b) B.i[b] = new_index[B.i[b]], B.j[b] = new_index[B.j[b]];
  B.for_each_array([&](auto& v) { compact(v, bond_to, nb); });
}

void Bonds::resize(int nb) {
  i.assign(nb, 0);
  j.assign(nb, 0);
  state.assign(nb, kIntact);
  length0.assign(nb, 0);
  radius.assign(nb, 0);
  kn.assign(nb, 0);
  ks.assign(nb, 0);
  type.assign(nb, 0);
  types.clear();
  fs.assign(nb, {});
  mn.assign(nb, 0);
  ms.assign(nb, {});
  kappa.assign(nb, 0);
  energy0.assign(nb, -1);
  damage.assign(nb, 0);
  ratio.assign(nb, 0);
  break_time.assign(nb, -1);
  break_mode.assign(nb, kTensile);
  block_start.clear();
}

void BondsOf::build(const std::vector<int32_t>& bi, const std::vector<int32_t>& bj, int n) {
  const int nb = static_cast<int>(bi.size());
  start.assign(n + 1, 0);
  for (int b = 0; b < nb; ++b) ++start[bi[b] + 1], ++start[bj[b] + 1];
  for (int p = 0; p < n; ++p) start[p + 1] += start[p];
  bond.assign(2 * static_cast<size_t>(nb), 0);
  std::vector<int32_t> fill(start.begin(), start.end() - 1);
  for (int b = 0; b < nb; ++b) bond[fill[bi[b]]++] = b, bond[fill[bj[b]]++] = b;
}

}  // namespace icedem
