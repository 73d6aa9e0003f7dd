#include "model/contact_model.h"

#include <algorithm>
#include <cmath>

#include "core/hot_loop.h"
#include "model/end_lanes.h"

namespace icedem {

namespace {

// One chunk of up to kContactLanes pairs, lane by lane (structure of arrays): the arithmetic
// of eq. [3]-[6] runs on all of them per vector instruction, and the energy sums stay scalar,
// in pair order, so that each thread adds exactly what the scalar loop added, in its order.
// Each lane does the scalar loop's operations in the same order, and the engine has no fused
// multiply-adds: the results are bit for bit those of one pair at a time, on any CPU.
struct alignas(64) ContactLanes {
  static constexpr int W = kContactLanes;
  int32_t pair[W];
  // Gathered: the two spheres' positions, velocities and spins, their radii (m) and masses
  // (kg), and the pair's tangential spring x_s (m).
  EndLanes<W> e;
  double ri[W], rj[W], mi[W], mj[W], sx[W], sy[W], sz[W];
  // Computed: the spring after the step; the force on i (N) and n x f_t (N); the step's
  // normal and tangential losses, stored energy and work (J).
  double fx[W], fy[W], fz[W], lx[W], ly[W], lz[W];
  double lost_n[W], lost_t[W], elastic[W], power[W];
};

}  // namespace

ICEDEM_HOT_LOOP
ContactStepResult contact_forces(const Particles& P, PairList& L, const ContactParams& cp,
                                 double dt, const RestingRuns* rest, int lanes) {
  if (lanes < 1 || lanes > kContactLanes) lanes = kContactLanes;
  const int np = L.size();
  const double zeta = damping_ratio(cp.restitution);
  const double kn = cp.kn, ks = cp.ks_ratio * cp.kn;
  const double ks_ratio = cp.ks_ratio, friction = cp.friction;
  const bool clamp = cp.clamp_normal;
  double dissipated = 0, elastic = 0, work = 0, tangential = 0;
  int active = 0;
  const uint8_t* asleep = rest ? rest->asleep : nullptr;
  const uint8_t* run_rests = rest ? rest->run_rests : nullptr;
  const double* run_energy = rest ? rest->run_energy : nullptr;
  const int runs = (np + kRestingRun - 1) / kRestingRun;
#pragma omp parallel reduction(+ : dissipated, elastic, work, tangential, active)
  {
    ContactLanes c;
    constexpr int W = ContactLanes::W;
    const Vec3 *pos = P.pos.data(), *vel = P.vel.data(), *omega = P.omega.data();
    const double *radius = P.radius.data(), *mass = P.mass.data();
    const int32_t *pi = L.i.data(), *pj = L.j.data();
    const Vec3* shear = L.shear.data();
    // The chunk's `count` pairs (lanes past it repeat the first; their results are unused).
    auto run_chunk = [&](int count) __attribute__((always_inline)) {
      for (int l = count; l < W; ++l) c.pair[l] = c.pair[0];
#pragma omp simd
      for (int l = 0; l < W; ++l) c.e.i[l] = pi[c.pair[l]], c.e.j[l] = pj[c.pair[l]];
      gather_ends(c.e, pos, vel, omega);
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        const int q = c.pair[l], i = c.e.i[l], j = c.e.j[l];
        c.ri[l] = radius[i], c.rj[l] = radius[j], c.mi[l] = mass[i], c.mj[l] = mass[j];
        c.sx[l] = shear[q].x, c.sy[l] = shear[q].y, c.sz[l] = shear[q].z;
      }
#pragma omp simd
      for (int l = 0; l < W; ++l) {
        const double dx = c.e.xj[l] - c.e.xi[l], dy = c.e.yj[l] - c.e.yi[l],
                     dz = c.e.zj[l] - c.e.zi[l];
        const double dist2 = dx * dx + dy * dy + dz * dz;
        const double ri = c.ri[l], rj = c.rj[l], rsum = ri + rj;
        const double dist = std::sqrt(dist2);
        const double nx = dx / dist, ny = dy / dist, nz = dz / dist;  // from i to j
        const double overlap = rsum - dist;                           // x_n > 0
        // Relative velocity of j's surface against i's at the contact point:
        // (v_j + w_j x (-rj n)) - (v_i + w_i x (ri n)).
        const double ajx = nx * -rj, ajy = ny * -rj, ajz = nz * -rj;
        const double aix = nx * ri, aiy = ny * ri, aiz = nz * ri;
        const double vx = (c.e.vxj[l] + (c.e.wyj[l] * ajz - c.e.wzj[l] * ajy)) -
                          (c.e.vxi[l] + (c.e.wyi[l] * aiz - c.e.wzi[l] * aiy));
        const double vy = (c.e.vyj[l] + (c.e.wzj[l] * ajx - c.e.wxj[l] * ajz)) -
                          (c.e.vyi[l] + (c.e.wzi[l] * aix - c.e.wxi[l] * aiz));
        const double vz = (c.e.vzj[l] + (c.e.wxj[l] * ajy - c.e.wyj[l] * ajx)) -
                          (c.e.vzi[l] + (c.e.wxi[l] * aiy - c.e.wyi[l] * aix));
        const double vn = vx * nx + vy * ny + vz * nz;  // < 0 while approaching
        const double vtx = vx - nx * vn, vty = vy - ny * vn, vtz = vz - nz * vn;
        const double mi = c.mi[l], mj = c.mj[l];
        const double m_eff = mi * mj / (mi + mj);
        const double cn = 2 * zeta * std::sqrt(m_eff * kn);  // eq. [5] with the effective mass
        const double cs = ks_ratio * cn;                     // C_s = 0.5 C_n
        // Normal force on j, eq. [3]: K_n x_n - C_n dx_n/dt (dx_n/dt = -vn).
        double fn = kn * overlap - cn * vn;
        if (clamp && fn < 0) fn = 0;
        c.lost_n[l] = cn * vn * vn * dt;
        // Tangential spring, turned into the current tangent plane, eq. [4].
        double sx = c.sx[l], sy = c.sy[l], sz = c.sz[l];
        const double xl2 = sx * sx + sy * sy + sz * sz;
        const double sn = sx * nx + sy * ny + sz * nz;
        const double tx = sx - nx * sn, ty = sy - ny * sn, tz = sz - nz * sn;
        const double tl2 = tx * tx + ty * ty + tz * tz;
        const double scale = std::sqrt(xl2 / tl2);
        if (xl2 > 0) {
          sx = tl2 > 0 ? tx * scale : 0;
          sy = tl2 > 0 ? ty * scale : 0;
          sz = tl2 > 0 ? tz * scale : 0;
        }
        const double stored_before = 0.5 * ks * (sx * sx + sy * sy + sz * sz);
        sx += vtx * dt, sy += vty * dt, sz += vtz * dt;
        double ftx = sx * ks + vtx * cs, fty = sy * ks + vty * cs, ftz = sz * ks + vtz * cs;
        const double cap = friction * std::abs(fn);
        // Compared squared: a sticking contact, the common case in a cover, needs no root.
        const double ftl2 = ftx * ftx + fty * fty + ftz * ftz;
        const double vt2 = vtx * vtx + vty * vty + vtz * vtz;
        if (ftl2 > cap * cap) {
          // Sliding: the force is mu |F_n| and the spring keeps only what it can hold. The
          // energy lost is the work of the force on the relative motion less what the spring
          // gained (the damper can turn the force away from the spring, so the slip length
          // alone is not it).
          const double ftl = std::sqrt(ftl2);
          const double ux = ftx / ftl, uy = fty / ftl, uz = ftz / ftl;
          ftx = ux * cap, fty = uy * cap, ftz = uz * cap;
          const double hold = cap / ks;
          sx = ux * hold, sy = uy * hold, sz = uz * hold;
          c.lost_t[l] = (ftx * vtx + fty * vty + ftz * vtz) * dt -
                        (0.5 * ks * (sx * sx + sy * sy + sz * sz) - stored_before);
        } else {
          c.lost_t[l] = cs * vt2 * dt;
        }
        c.sx[l] = sx, c.sy[l] = sy, c.sz[l] = sz;
        c.elastic[l] = 0.5 * kn * overlap * overlap + 0.5 * ks * (sx * sx + sy * sy + sz * sz);
        const double fx = nx * -fn + ftx, fy = ny * -fn + fty, fz = nz * -fn + ftz;  // on i
        c.fx[l] = fx, c.fy[l] = fy, c.fz[l] = fz;
        c.power[l] = (fx * vx + fy * vy + fz * vz) * dt;  // on both spheres, torques included
        // The torques on i, ri n x ft, and on j, (-rj n) x (-ft), are each sphere's radius
        // times n x ft: the gather multiplies by it.
        c.lx[l] = ny * ftz - nz * fty, c.ly[l] = nz * ftx - nx * ftz, c.lz[l] = nx * fty - ny * ftx;
      }
      // The pairs' results and the sums, in pair order.
      for (int l = 0; l < count; ++l) {
        const int q = c.pair[l];
        ++active;
        dissipated += c.lost_n[l];
        dissipated += c.lost_t[l];
        tangential += c.lost_t[l];
        L.shear[q] = {c.sx[l], c.sy[l], c.sz[l]};
        elastic += c.elastic[l];
        L.f_on_i[q] = {c.fx[l], c.fy[l], c.fz[l]};
        work -= c.power[l];
        L.lever_torque[q] = {c.lx[l], c.ly[l], c.lz[l]};
      }
    };
    // Each thread takes its pairs in order (a static schedule gives it one run of them), in
    // chunks; the last, short chunk after the loop.
    int count = 0;
    // Most listed pairs are apart (within the skin only): they are settled here, and only
    // the touching ones go into the lanes.
    auto visit = [&](int q) __attribute__((always_inline)) {
      const int i = pi[q], j = pj[q];
      const Vec3 d = pos[j] - pos[i];
      const double dist2 = norm2(d), rsum = radius[i] + radius[j];
      const bool apart = dist2 >= rsum * rsum || dist2 == 0;
      if (asleep && asleep[i] && asleep[j]) {
        // At rest: the spring holds what it held, and a pair apart was emptied when it parted
        // (or listed empty since), so nothing of it is written.
        if (!apart) {
          const double overlap = rsum - std::sqrt(dist2);
          elastic += 0.5 * kn * overlap * overlap + 0.5 * ks * norm2(L.shear[q]);
        }
        return;
      }
      if (apart) {
        L.shear[q] = Vec3{};
        L.f_on_i[q] = L.lever_torque[q] = Vec3{};
        return;
      }
      c.pair[count++] = q;
      if (count == lanes) run_chunk(count), count = 0;
    };
    if (!run_rests) {
#pragma omp for schedule(static)
      for (int q = 0; q < np; ++q) visit(q);
    } else {  // by runs of pairs, each wholly at rest counted at once
#pragma omp for schedule(static)
      for (int r = 0; r < runs; ++r) {
        if (run_rests[r]) {
          elastic += run_energy[r];
          continue;
        }
        const int end = std::min(np, (r + 1) * kRestingRun);
        for (int q = r * kRestingRun; q < end; ++q) visit(q);
      }
    }
    if (count > 0) run_chunk(count);
  }
  return {dissipated, elastic, work, active, tangential};
}

double contact_stored_energy(const Particles& P, const PairList& L, const ContactParams& cp) {
  const double kn = cp.kn, ks = cp.ks_ratio * cp.kn;
  double e = 0;
  for (int q = 0; q < L.size(); ++q) {
    const int i = L.i[q], j = L.j[q];
    const Vec3 d = P.pos[j] - P.pos[i];
    const double dist2 = norm2(d), rsum = P.radius[i] + P.radius[j];
    if (dist2 >= rsum * rsum || dist2 == 0) continue;  // apart: as contact_forces counts it
    const double overlap = rsum - std::sqrt(dist2);
    e += 0.5 * kn * overlap * overlap + 0.5 * ks * norm2(L.shear[q]);
  }
  return e;
}

void rest_contact_runs(const Particles& P, const PairList& L, const ContactParams& cp,
                       const uint8_t* asleep, std::vector<uint8_t>& rests,
                       std::vector<double>& energy) {
  const int np = L.size(), runs = (np + kRestingRun - 1) / kRestingRun;
  rests.resize(static_cast<size_t>(runs));  // grows only past every earlier list's runs
  energy.resize(static_cast<size_t>(runs));
  const double kn = cp.kn, ks = cp.ks_ratio * cp.kn;
#pragma omp parallel for schedule(static)
  for (int r = 0; r < runs; ++r) {
    const int end = std::min(np, (r + 1) * kRestingRun);
    bool all = true;
    double e = 0;
    for (int q = r * kRestingRun; all && q < end; ++q) {
      const int i = L.i[q], j = L.j[q];
      all = asleep[i] && asleep[j];
      const Vec3 d = P.pos[j] - P.pos[i];
      const double dist2 = norm2(d), rsum = P.radius[i] + P.radius[j];
      if (all && !(dist2 >= rsum * rsum || dist2 == 0)) {  // touching: as contact_forces counts it
        const double overlap = rsum - std::sqrt(dist2);
        e += 0.5 * kn * overlap * overlap + 0.5 * ks * norm2(L.shear[q]);
      }
    }
    rests[r] = all;
    energy[r] = all ? e : 0;
  }
}

}  // namespace icedem
