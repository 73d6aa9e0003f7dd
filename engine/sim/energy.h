// The energy ledger of a run: what is stored, what was dissipated, what the hull put in, and,
// per part of the step, how well that part kept its own books step by step, so that a jump of
// the balance can be traced to the part it came from (issue 17).
#pragma once
#include <string>

namespace icedem {

// The parts of the step that exchange energy with the spheres.
enum class LedgerPart { kBonds, kContacts, kHull, kWater, kBoundary, kGravity, kCount };
constexpr int kLedgerParts = static_cast<int>(LedgerPart::kCount);
inline const char* ledger_part_name(LedgerPart p) {
  static const char* names[] = {"bonds",    "contacts", "hull_contact", "water",
                                "boundary", "gravity",  "motion"};
  return names[static_cast<int>(p)];  // kCount names the motion (the integrator's share)
}

// Where the dissipated energy went, by mechanism. `hull_crushing` is what crushing at the hull took
// off the spheres (wall.crushing_strength), `boundary` the tethers' dashpots and the tethers
// released (where the hull reaches the band, or the moving window's front passes it), `rest` the
// kinetic energy of spheres stopped as they fell asleep (sim/sleep.h).
enum class Loss {
  kBondFracture,     // released by bond damage: the softening branch of Fig. 1b, to breakage
  kBondDamping,      // the bonds' viscous damping
  kContactDamping,   // sphere-sphere contacts' normal damping (eq. [3], [5]-[6])
  kContactFriction,  // their friction slip and tangential damping (eq. [4])
  kHullDamping,      // the wall's normal damping
  kHullFriction,     // the wall's friction slip
  kHullCrushing,
  kWater,  // drag force and torque
  kBoundary,
  kRest,
  kCount
};
constexpr int kLossKinds = static_cast<int>(Loss::kCount);
inline const char* loss_name(Loss k) {
  static const char* names[] = {
      "bond_fracture", "bond_damping",  "contact_damping", "contact_friction", "hull_damping",
      "hull_friction", "hull_crushing", "water",           "boundary",         "rest"};
  return names[static_cast<int>(k)];
}
// The column of energy.csv and the key of summary.json's steady_power_w that carry mechanism k:
// "dissipated_" and its name.
inline std::string loss_key(int k) {
  return std::string("dissipated_") + loss_name(static_cast<Loss>(k));
}

// Energy ledger (J).
struct Energy {
  double kinetic = 0;           // translational + rotational
  double bond_elastic = 0;      // stored in intact and softening bonds
  double contact_elastic = 0;   // stored in sphere-sphere contact springs
  double wall_elastic = 0;      // stored in sphere-hull contact springs
  double gravity = 0;           // m g z, relative to z = water level
  double buoyancy = 0;          // potential of the buoyancy force, relative to water level
  double boundary_elastic = 0;  // stored in the boundary tethers
  double hull_work = 0;         // work done by the hull on the ice, cumulative
  double dissipated = 0;  // damping, friction, drag, bond softening, released tethers, cumulative
  // The same, by mechanism (J, cumulative): sums to `dissipated` up to rounding.
  double dissipated_by[kLossKinds] = {};
  // The moving window (sim/ice_window.h): stored energy its new strips brought in less what
  // the spheres removed astern carried out, cumulative; 0 without it.
  double window_exchange = 0;
  // The step's own check of each part's books: a part's residual over one step is the change
  // of its stored energy, plus what it dissipated, plus the work its forces did on the spheres
  // (sum of F . v dt, v the half-step velocity), less the hull's work for the hull contact;
  // the motion's is the change of kinetic energy less the work of every part. Each is zero up
  // to the step's error (about F^2 dt^2 / m); a part that makes or loses energy in a jump shows
  // it in one step. Here: the largest residual in size of each part since the last
  // Simulation::begin_ledger_interval() (J, signed) and the time of its step (s). Index
  // kLedgerParts is the motion.
  double step_residual[kLedgerParts + 1] = {};
  double step_residual_t[kLedgerParts + 1] = {};

  // Kinetic + elastic + potential.
  double stored() const {
    return kinetic + bond_elastic + contact_elastic + wall_elastic + boundary_elastic + gravity +
           buoyancy;
  }
  // stored + dissipated - hull work - what the window exchanged: stays at its t = 0 value
  // when the books close.
  double balance() const { return stored() + dissipated - hull_work - window_exchange; }
};

}  // namespace icedem
