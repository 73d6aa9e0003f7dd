// The resisting boundary (seed Fig. 1a): the particles in a band along the far edge and both
// sides are tied to where they started by a spring and dashpot, standing in for the ice field
// beyond the modelled cover. The tether's stiffness is that of one bond, so the band's
// particles feel the field as if it went on; its damping absorbs the waves that would
// otherwise reflect from a free edge. The tether holds vertically too (boundary.vertical):
// without it a finite cover is a floe that a bow's downward push sinks as a whole, since a
// fully submerged sheet gains only (rho_w - rho_i) / rho_i = 5.7 % of its weight in buoyancy.
#pragma once
#include "core/params.h"
#include "core/state.h"

namespace icedem {

struct BoundaryStepResult {
  double dissipated = 0;  // J lost in the dashpots this step
  double elastic = 0;     // J stored in the tethers
  double work = 0;        // J this step: work of the tethers on the spheres
};

// `k_tether` (N/m) is the spring of each held particle.
BoundaryStepResult boundary_forces(Particles& P, const BoundaryParams& bp, double k_tether,
                                   double dt);

// Energy stored in particle i's tether (J), as boundary_forces counts it.
double tether_energy(const Particles& P, int i, const BoundaryParams& bp, double k_tether);

// Where the hull reaches the band, the ice field the band stands for ends: the particle is
// released (its kBoundary flag cleared) and becomes free ice, so that a ship that runs to the
// end of the modelled cover leaves it, as in the seed's third stage ("the force decreases when
// the icebreaker runs out of the ice field"). A tether left holding would pull its particle
// towards an anchor the hull has passed over, into the hull (issue 17: the fast ship's
// divergence). Returns the tether's stored energy, which the caller books as dissipated.
double release_tether(Particles& P, int i, const BoundaryParams& bp, double k_tether);

}  // namespace icedem
