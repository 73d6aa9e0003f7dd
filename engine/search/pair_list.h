// Candidate pairs for free contacts: a Verlet list built from a cell grid (O(N)), kept
// while no particle has moved more than half the skin since the build. Each pair carries
// its tangential spring history across rebuilds.
#pragma once
#include <vector>

#include "core/state.h"

namespace icedem {

struct PairList {
  // Pairs i < j whose surfaces were within `skin` at the build, sorted by (i, j).
  std::vector<int32_t> i, j;       // particle indices                              np
  std::vector<Vec3> shear;         // tangential spring displacement x_s (m)        np
  std::vector<Vec3> f_on_i;        // contact force on i this step (N); -f on j     np
  std::vector<Vec3> lever_torque;  // n x f_t (N): each sphere's torque is its radius times it np
  std::vector<int32_t> start;      // CSR by i: pairs of i are [start[i], start[i+1])   n + 1
  Incidence incidence;             // pairs touching each particle, for the gather
  std::vector<Vec3> pos_at_build;  // positions at the last build (m)               n
  double skin = 0;                 // m
  long long builds = 0;

  int size() const { return static_cast<int>(i.size()); }
};

// Scratch space of the cell grid, kept between builds so a build allocates only when the
// counts exceed every earlier build.
struct CellGrid {
  std::vector<int32_t> cell_of;  // n
  std::vector<int32_t> cell_start, cell_items;
  std::vector<int32_t> count;    // n
  std::vector<int32_t> offsets;  // n + 1: pairs of each particle, then their prefix sums
  std::vector<int32_t> new_i, new_j;
  std::vector<Vec3> new_shear;
};

// True when some particle moved more than skin/2 since the last build. `moved`: the spheres
// that moved since the last check (null: any may have); the others stand where they stood.
bool pair_list_stale(const Particles& P, const PairList& L, const SphereSet* moved = nullptr);

// Renumbers the listed pairs after spheres were removed (new_index[k] < 0) or appended (the
// list then has n_new spheres, the appended ones without pairs), keeping each kept pair's
// shear history for the next build_pair_list; the pairs of a removed sphere are dropped.
// new_index must increase over the kept spheres.
void remap_pair_list(PairList& L, const std::vector<int32_t>& new_index, int n_new);

// Rebuilds the list: every pair within r_i + r_j + skin, keeping the shear history of pairs
// that were already listed.
void build_pair_list(const Particles& P, PairList& L, CellGrid& grid);

}  // namespace icedem
