// The two ends of W bonds or contact pairs, lane by lane: what the bond and contact loops
// gather from the particles before their lane arithmetic (model/bond_model.cpp,
// model/contact_model.cpp).
#pragma once
#include <cstdint>

#include "core/vec3.h"

namespace icedem {

// clang-format off
template <int W>
struct alignas(64) EndLanes {
  int32_t i[W], j[W];                                   // particle indices of the two ends
  double xi[W], yi[W], zi[W], xj[W], yj[W], zj[W];       // positions (m)
  double vxi[W], vyi[W], vzi[W], vxj[W], vyj[W], vzj[W]; // velocities (m/s)
  double wxi[W], wyi[W], wzi[W], wxj[W], wyj[W], wzj[W]; // angular velocities (rad/s)
};
// clang-format on

// Fills every lane's positions, velocities and spins from the particles' arrays, for the
// indices already in e.i and e.j. Inlined into each hot loop's clones (core/hot_loop.h), so
// the loop becomes one gather instruction a field where the CPU has them.
template <int W>
inline __attribute__((always_inline)) void gather_ends(EndLanes<W>& e, const Vec3* pos,
                                                       const Vec3* vel, const Vec3* omega) {
#pragma omp simd
  for (int l = 0; l < W; ++l) {
    const int i = e.i[l], j = e.j[l];
    e.xi[l] = pos[i].x, e.yi[l] = pos[i].y, e.zi[l] = pos[i].z;
    e.xj[l] = pos[j].x, e.yj[l] = pos[j].y, e.zj[l] = pos[j].z;
    e.vxi[l] = vel[i].x, e.vyi[l] = vel[i].y, e.vzi[l] = vel[i].z;
    e.vxj[l] = vel[j].x, e.vyj[l] = vel[j].y, e.vzj[l] = vel[j].z;
    e.wxi[l] = omega[i].x, e.wyi[l] = omega[i].y, e.wzi[l] = omega[i].z;
    e.wxj[l] = omega[j].x, e.wyj[l] = omega[j].y, e.wzj[l] = omega[j].z;
  }
}

}  // namespace icedem
