// The water under the ice: buoyancy of each sphere's submerged cap and drag of the water on
// the submerged part, relative to the current.
#pragma once
#include "core/params.h"
#include "core/state.h"

namespace icedem {

struct WaterStepResult {
  double dissipated = 0;  // J: work of the drag force and torque against the particles' motion
  double work = 0;        // J: work of buoyancy and drag on the spheres (F . v + T . w) dt
  double stored = 0;      // J: potential of the buoyancy forces (rho_w g buoyancy_potential)
};

// Adds buoyancy rho_w g V_sub (up) of the ice each particle stands for (model/buoyancy.h), drag
// -1/2 rho_w C_d A f |u| u with u the velocity relative to the current and f = V_sub / V, and the
// drag torque -C_r rho_w r^5 f |w| w.
// `only`: the spheres to act on (every one by default; with sleeping ice the awake ones,
// sim/sleep.h). `potential` (per particle, or null): each sphere acted on keeps its buoyancy
// potential (J) there; a sleeping one's stays what it was, and the caller counts it.
WaterStepResult water_forces(Particles& P, const WaterParams& wp, double gravity, double dt,
                             SphereSet only = {}, double* potential = nullptr);

}  // namespace icedem
