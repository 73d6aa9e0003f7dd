#include "model/water_model.h"

#include "model/buoyancy.h"

namespace icedem {

WaterStepResult water_forces(Particles& P, const WaterParams& wp, double g, double dt,
                             SphereSet only, double* potential) {
  const Vec3 current{wp.current_x, wp.current_y, 0};
  double dissipated = 0, work = 0, stored = 0;
  const int n = only.size(P.size());
#pragma omp parallel for schedule(static) reduction(+ : dissipated, work, stored)
  for (int k = 0; k < n; ++k) {
    const int i = only[k];
    if (potential) potential[i] = 0;
    const double r = P.radius[i];
    const double z = P.pos[i].z - wp.level, c = P.cell_height[i];
    const double v_sub = particle_submerged_volume(r, P.volume[i], c, z);
    if (v_sub <= 0) continue;
    // Drag on the sphere's frontal area, in the share of it under water.
    const double frac = c > 0 ? v_sub / P.volume[i] : v_sub / (4.0 / 3.0 * kPi * r * r * r);
    const Vec3 u = P.vel[i] - current;
    const Vec3 drag = u * (-0.5 * wp.density * wp.drag_coefficient * kPi * r * r * frac * norm(u));
    const Vec3 tdrag = P.omega[i] * (-wp.rotational_drag * wp.density * r * r * r * r * r * frac *
                                     norm(P.omega[i]));
    const Vec3 f = Vec3{0, 0, wp.density * g * v_sub} + drag;
    P.force[i] += f;
    P.torque[i] += tdrag;
    dissipated -= (dot(drag, P.vel[i]) + dot(tdrag, P.omega[i])) * dt;
    work += (dot(f, P.vel[i]) + dot(tdrag, P.omega[i])) * dt;
    const double e = wp.density * g * particle_buoyancy_potential(r, P.volume[i], c, z);
    stored += e;
    if (potential) potential[i] = e;
  }
  return {dissipated, work, stored};
}

}  // namespace icedem
