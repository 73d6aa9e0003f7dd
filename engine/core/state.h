// The simulation state as structure-of-arrays. Every array is sized once when the scene
// is built (or grows between steps); nothing here is allocated inside a step.
#pragma once
#include <cstdint>
#include <vector>

#include "core/vec3.h"

namespace icedem {

enum ParticleFlag : uint8_t {
  kBoundary = 1,  // held by the resisting boundary (Fig. 1a)
  kFixed = 2,     // does not move (clamped supports in tests and demonstrations)
};

// The spheres a per-sphere pass visits: the `count` listed ones in ascending order (sleeping
// ice's awake spheres, sim/sleep.h), or with a null index every sphere, 0 .. n - 1 (a pass
// given the default SphereSet{} takes n from the particles).
struct SphereSet {
  const int32_t* index = nullptr;
  int count = 0;
  int size(int n) const { return index ? count : n; }
  int operator[](int k) const { return index ? index[k] : k; }
};

// Bonds or contact pairs at rest (sim/sleep.h), for the loops that skip them: `asleep` per
// particle (1 = asleep), and per run of kRestingRun consecutive bonds or pairs (run r holds
// [r R, (r + 1) R)) `run_rests` (1 = every one of them joins two sleeping spheres) and
// `run_energy`, the stored energy they hold (J). The runs may be null: then each bond or pair
// is judged by its ends alone.
constexpr int kRestingRun = 64;
struct RestingRuns {
  const uint8_t* asleep = nullptr;
  const uint8_t* run_rests = nullptr;
  const double* run_energy = nullptr;
};

// Spheres of ice. n = number of particles.
// (a table of type, name, meaning (unit) and length: kept as aligned by hand)
// clang-format off
struct Particles {
  std::vector<Vec3> pos;          // centre position, world frame (m)            n
  std::vector<Vec3> vel;          // velocity (m/s)                                n
  std::vector<Vec3> omega;        // angular velocity (rad/s)                      n
  std::vector<Vec3> force;        // total force of the current step (N)           n
  std::vector<Vec3> torque;       // total torque of the current step (N m)        n
  std::vector<double> radius;     // sphere radius (m)                             n
  std::vector<double> mass;       // kg                                            n
  std::vector<double> inertia;    // moment of inertia 2/5 m r^2 (kg m^2)          n
  // The solid ice a sphere stands for: its share of the cover's volume (its lattice or
  // packing cell, m^3), whose mass it carries and whose immersed part its buoyancy follows;
  // cell_height > 0 is that cell's height (m), a prism through its layer. cell_height = 0:
  // the sphere stands for itself (volume 4/3 pi r^3, buoyancy of the spherical cap).
  std::vector<double> volume;     // m^3                                           n
  std::vector<double> cell_height;// m                                             n
  std::vector<Vec3> anchor;       // initial position, for the boundary tether (m) n
  std::vector<uint8_t> flags;     // ParticleFlag bits                             n
  std::vector<int32_t> broken;    // bonds of this particle that have broken       n
  std::vector<float> damage;      // largest damage among its bonds (0..1)         n
  std::vector<float> stress;      // largest bond stress ratio sigma/sigma_c       n
  // Depth crushed off the sphere by the hull (m; model/hull_contact.h). Sized n only when
  // wall.crushing_strength > 0, otherwise empty.                                 n or 0
  std::vector<double> crushed;
  // The moving window's tile particle each sphere copies (sim/ice_window.h). Sized n only
  // with window.enabled, otherwise empty.                                      n or 0
  std::vector<int32_t> tile;

  int size() const { return static_cast<int>(pos.size()); }
  void resize(int n);
  // Grows every array in use (sized n) to n_new, the new entries zero.
  void grow(int n_new);
  // Calls f on every per-particle array (for reordering or compacting them all at once).
  template <class F>
  void for_each_array(F&& f) {
    f(pos), f(vel), f(omega), f(force), f(torque), f(radius), f(mass), f(inertia), f(volume);
    f(cell_height), f(anchor);
    f(flags), f(broken), f(damage), f(stress), f(crushed), f(tile);
  }
};
// clang-format on

enum BondState : uint8_t { kIntact = 0, kSoftening = 1, kBroken = 2 };
enum BreakMode : uint8_t { kTensile = 0, kShear = 1 };

// Constants shared by every bond of the same geometry, stiffness and end masses, so the bond
// loop multiplies instead of dividing (a lattice of equal spheres has one type).
// (a table of type, name, meaning (unit) and length: kept as aligned by hand)
// clang-format off
struct BondType {
  double length0 = 0;    // m, centre distance at creation
  double frac_i = 0.5;   // ri / (ri + rj): share of the length from i to the bond centre
  double inv_area = 0;   // 1 / A, A = pi R^2 (1/m^2)
  double r_over_i = 0;   // R / I, I = pi R^4 / 4 (1/m^3)
  double r_over_j = 0;   // R / J, J = pi R^4 / 2 (1/m^3)
  double kn_a = 0;       // k_n A (N/m)
  double ks_a = 0;       // k_s A (N/m)
  double kn_i = 0;       // k_n I (N m/rad)
  double ks_j = 0;       // k_s J (N m/rad)
  double cn = 0;         // normal damping 2 zeta sqrt(m_eff k_n A) (N s/m), undamaged
  double cs = 0;         // shear damping 2 zeta sqrt(m_eff k_s A) (N s/m), undamaged
  double half_inv[4] = {};  // 1 / (2 k) for k = k_n A, k_s A, k_s J, k_n I: elastic energy factors
};
// clang-format on

// Parallel bonds (Potyondy & Cundall 2004) between particles i < j. nb = number of bonds.
// A broken bond stays in the arrays with state kBroken, so indices never shift.
// The simulation sorts them by i and cuts them into blocks of consecutive particles
// (block_bonds) such that blocks two apart share no particle, so the bond loop adds each
// bond's force to both its particles directly: even blocks in parallel, then odd ones, with
// no race, no atomics and a summation order that does not depend on the thread count.
// (a table of type, name, meaning (unit) and length: kept as aligned by hand)
// clang-format off
struct Bonds {
  std::vector<int32_t> i, j;      // particle indices                              nb
  std::vector<uint8_t> state;     // BondState                                     nb
  // Creation parameters: bond_types folds them into `types`, and the Simulation then
  // releases them (empty while it runs; read B.types[B.type[b]] instead).
  std::vector<double> length0;    // centre distance at creation (m)               nb
  std::vector<double> radius;     // bond radius R_bar = lambda min(ri, rj) (m)     nb
  std::vector<double> kn;         // normal stiffness k_n_bar (Pa/m)               nb
  std::vector<double> ks;         // shear stiffness k_s_bar (Pa/m)                nb
  std::vector<uint32_t> type;     // index into `types`                             nb
  std::vector<BondType> types;    // constants of each bond type (set by bond_types())
  std::vector<Vec3> fs;           // elastic shear force, incremental (N)           nb
  std::vector<double> mn;         // elastic twisting moment about the axis (N m)   nb
  std::vector<Vec3> ms;           // elastic bending moment (N m)                   nb
  std::vector<double> kappa;      // largest stress ratio reached (1 = onset of damage) nb
  std::vector<double> energy0;    // undamaged elastic energy at the last step (J)  nb
  std::vector<float> damage;      // 0 intact .. 1 broken                          nb
  std::vector<float> ratio;       // current max(sigma/sigma_c, tau/tau_c)          nb
  std::vector<double> break_time; // s; < 0 while not broken                       nb
  std::vector<uint8_t> break_mode;// BreakMode: which of eq. [1], [2] failed it      nb
  // Block k's bonds are [block_start[k], block_start[k + 1]); empty until block_bonds.
  std::vector<int32_t> block_start;   //                                          blocks + 1

  int size() const { return static_cast<int>(i.size()); }
  void resize(int nb);
  // Grows every per-bond array in use (sized nb) to nb_new: the new bonds intact and unloaded.
  void grow(int nb_new);
  // Calls f on every per-bond array (not `types` or `block_start`); the creation parameters
  // are among them, and are empty once the Simulation has released them.
  template <class F>
  void for_each_array(F&& f) {
    f(i), f(j), f(state), f(length0), f(radius), f(kn), f(ks), f(type), f(fs), f(mn), f(ms), f(kappa);
    f(energy0), f(damage), f(ratio), f(break_time), f(break_mode);
  }
};
// clang-format on

// Per-particle incidence lists in CSR form: for particle p the entries
// [start[p], start[p+1]) name an item (bond or contact pair) and whether p is its first end.
// (a table of type, name, meaning (unit) and length: kept as aligned by hand)
// clang-format off
struct Incidence {
  std::vector<int32_t> start;     // n + 1
  std::vector<int32_t> item;      // bond or pair index
  std::vector<uint8_t> first;     // 1 if p is the item's first particle
};
// clang-format on

// Each particle's bonds in CSR form: particle p's are bond[start[p]] .. bond[start[p+1] - 1],
// every bond listed at both its ends, broken ones too (they keep their index; read B.state).
// Built between steps (build), when the bonds or the particle count change; from any list of
// pairs (i[b], j[b]), b < nb, over particles 0 .. n - 1 (the moving window's tile lists its own).
// (a table of type, name, meaning (unit) and length: kept as aligned by hand)
// clang-format off
struct BondsOf {
  std::vector<int32_t> start;     // n + 1
  std::vector<int32_t> bond;      // bond index                                    2 nb
  void build(const std::vector<int32_t>& i, const std::vector<int32_t>& j, int n);
  void build(const Bonds& B, int n) { build(B.i, B.j, n); }
};
// clang-format on

// Removes the particles with new_index[k] < 0 and every bond that touches one, in place; the
// rest keep their order, particle k becoming new_index[k] (increasing over the kept ones,
// `kept` of them) and each kept bond's ends renumbered. Arrays not in use stay empty.
// `trim`: give back the room the removed ones took (the moving window keeps it for the
// spheres it adds next).
void remove_particles(Particles& P, Bonds& B, const std::vector<int32_t>& new_index, int kept,
                      bool trim = true);

// One recorded bond break.
// (a table of type, name, meaning (unit) and length: kept as aligned by hand)
// clang-format off
struct BreakEvent {
  double time;                    // s
  Vec3 position;                  // bond centre (m)
  int32_t bond;                   // bond index
  uint8_t mode;                   // BreakMode
};
// clang-format on

}  // namespace icedem
