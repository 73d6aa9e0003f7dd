// Free contacts between spheres: linear spring-dashpot normal force with Coulomb-capped
// tangential spring, seed eq. [3]-[6].
#pragma once
#include "core/params.h"
#include "core/state.h"
#include "search/pair_list.h"

namespace icedem {

// Damping ratio from restitution, seed eq. [6].
inline double damping_ratio(double e) {
  const double le = std::log(e);
  return -le / std::sqrt(kPi * kPi + le * le);
}

struct ContactStepResult {
  double dissipated = 0;  // J this step: normal and tangential damping, friction slip
  double elastic = 0;     // J stored in the springs at the end of the step
  double work = 0;        // J this step: work of the contact forces on the spheres (-f . v dt)
  int active = 0;         // pairs in contact
  double tangential = 0;  // J this step: friction slip and tangential damping (part of dissipated)
};

// Computes the force of every listed pair (PairList::f_on_i, lever_torque).
// As in Potyondy & Cundall's bonded-particle model, the contact acts in parallel with a
// bond: bonded neighbours that overlap push apart as any other pair, so when a bond
// breaks under compression no contact force appears out of nothing. Thread-parallel.
// The arithmetic runs on kContactLanes pairs at a time; `lanes` < kContactLanes fills only that
// many lanes of each chunk (1: one pair at a time, with bit for bit the same results: tests).
// `rest` (or null; core/state.h RestingRuns, sim/sleep.h): a pair of two sleeping spheres is
// skipped, its force and spring left as they were, and its stored energy counted as they hold
// it; a run of kRestingRun pairs wholly at rest is skipped at once, counting its energy.
constexpr int kContactLanes = 8;
ContactStepResult contact_forces(const Particles& P, PairList& L, const ContactParams& cp,
                                 double dt, const RestingRuns* rest = nullptr,
                                 int lanes = kContactLanes);

// The energy stored in the listed pairs' springs at the particles' present positions (J), as
// contact_forces counts it: 1/2 K_n overlap^2 + 1/2 K_s |x_s|^2 over the touching pairs.
double contact_stored_energy(const Particles& P, const PairList& L, const ContactParams& cp);

// Marks the runs of kRestingRun listed pairs wholly at rest, both spheres of every pair asleep
// (`asleep` per particle), in `rests`, and the stored energy each such run holds (J), as
// contact_forces would count it pair by pair, in `energy`; both sized to the runs.
void rest_contact_runs(const Particles& P, const PairList& L, const ContactParams& cp,
                       const uint8_t* asleep, std::vector<uint8_t>& rests,
                       std::vector<double>& energy);

}  // namespace icedem
