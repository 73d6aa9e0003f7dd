#include "sim/sleep.h"

#include <algorithm>
#include <cmath>

#include "core/mat3.h"
#include "model/hull_contact.h"
#include "search/pair_list.h"

namespace icedem {

namespace {

// Inside the hull's zone: its bounding box, in the ship frame, widened by the margin.
bool in_hull_zone(const SleepRules& r, const ShipPose* pose, const Vec3& x) {
  if (!r.has_hull || !pose) return false;
  const Vec3 q = transpose_times(pose->rot, x - pose->position);
  const double m = r.margin;
  return q.x > r.hull_lo.x - m && q.x < r.hull_hi.x + m && q.y > r.hull_lo.y - m &&
         q.y < r.hull_hi.y + m && q.z > r.hull_lo.z - m && q.z < r.hull_hi.z + m;
}

// The hull's zone's bounding box in the world (its eight corners turned by the pose), for a
// quick test before the exact one; empty without a hull.
struct WorldBox {
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  bool holds(const Vec3& x) const {
    return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
  }
};
WorldBox zone_world_box(const SleepRules& r, const ShipPose* pose) {
  WorldBox b;
  if (!r.has_hull || !pose) return b;
  const double m = r.margin;
  for (int k = 0; k < 8; ++k) {
    const Vec3 q{(k & 1) ? r.hull_hi.x + m : r.hull_lo.x - m,
                 (k & 2) ? r.hull_hi.y + m : r.hull_lo.y - m,
                 (k & 4) ? r.hull_hi.z + m : r.hull_lo.z - m};
    const Vec3 x = pose->rot * q + pose->position;
    b.lo = {std::min(b.lo.x, x.x), std::min(b.lo.y, x.y), std::min(b.lo.z, x.z)};
    b.hi = {std::max(b.hi.x, x.x), std::max(b.hi.y, x.y), std::max(b.hi.z, x.z)};
  }
  // Widened by a rounding's worth, so the quick test never rejects what the exact one holds.
  const double eps = 1e-9 * (1 + std::abs(b.lo.x) + std::abs(b.hi.x) + std::abs(b.lo.y) +
                             std::abs(b.hi.y) + std::abs(b.lo.z) + std::abs(b.hi.z));
  b.lo = b.lo - Vec3{eps, eps, eps}, b.hi = b.hi + Vec3{eps, eps, eps};
  return b;
}

// Faster than the rest speed, by translation or by spin at the surface.
bool moving(const Particles& P, int i, double v2) {
  return norm2(P.vel[i]) >= v2 || norm2(P.omega[i]) * P.radius[i] * P.radius[i] >= v2;
}

// Whether a sleeping sphere's net force or torque reaches the bound it had to stay under to
// fall asleep (sleep_pass): |F| >= m a_s or |T| >= I a_s / r.
bool pressed(const Particles& P, int i, double a) {
  const double m = P.mass[i], I = P.inertia[i], ri = P.radius[i];
  return norm2(P.force[i]) >= (m * a) * (m * a) ||
         norm2(P.torque[i]) * ri * ri >= (I * a) * (I * a);
}

// Lists, ascending, the spheres whose flag is 0 (the awake ones, or those not resting), within
// the room init_sleep reserved: nothing is allocated in a step.
void list_unflagged(const std::vector<uint8_t>& flag, std::vector<int32_t>& out) {
  const int n = static_cast<int>(flag.size());
  int count = 0;
  for (int i = 0; i < n; ++i) count += !flag[i];
  out.resize(static_cast<size_t>(count));
  int32_t* o = out.data();
  int k = 0;
  for (int i = 0; i < n; ++i)
    if (!flag[i]) o[k++] = i;
}

// Whether sphere j, awake, disturbs a sleeping neighbour: it moves faster than the rest speed
// (a fixed sphere: at all), or it has a broken bond.
bool disturbs(const Particles& P, int j, double v2) {
  if (P.broken[j] > 0) return true;
  if (P.flags[j] & kFixed) return norm2(P.vel[j]) > 0 || norm2(P.omega[j]) > 0;
  return moving(P, j, v2);
}

// Calls f(k) for every bonded and listed contact neighbour k of p.
template <class F>
void for_each_neighbour(const Bonds& B, const PairList& L, const SleepState& s, int p, F&& f) {
  for (int e = s.bonds.start[p]; e < s.bonds.start[p + 1]; ++e) {
    const int b = s.bonds.bond[e];
    f(B.i[b] == p ? B.j[b] : B.i[b]);
  }
  if (L.incidence.start.empty()) return;
  for (int e = L.incidence.start[p]; e < L.incidence.start[p + 1]; ++e) {
    const int q = L.incidence.item[e];
    f(L.incidence.first[e] ? L.j[q] : L.i[q]);
  }
}

}  // namespace

void init_sleep(SleepState& s, const Bonds& B, int n) {
  s.asleep.assign(n, 0);
  s.resting.assign(n, 0);
  s.wake.assign(n, 0);
  s.quiet.assign(n, 0);
  s.bonds.build(B, n);
  const int nb = B.size();
  const size_t runs = static_cast<size_t>((nb + kRestingRun - 1) / kRestingRun);
  s.run_rests.assign(runs, 0);
  s.run_energy.assign(runs, 0);
  s.awake = n;
  s.awake_list.reserve(n);
  list_awake(s);
  s.force_list.reserve(n);
  list_forced(s);
  s.stale = false;
  s.awake_sum = 0;
  s.steps = 0;
}

void list_awake(SleepState& s) {
  list_unflagged(s.asleep, s.awake_list);
}

void list_forced(SleepState& s) {
  list_unflagged(s.resting, s.force_list);
}

void rest_bond_runs(const Bonds& B, SleepState& s) {
  const int nb = B.size(), runs = static_cast<int>(s.run_rests.size());
  const uint8_t* resting = s.resting.data();
#pragma omp parallel for schedule(static)
  for (int r = 0; r < runs; ++r) {
    const int end = std::min(nb, (r + 1) * kRestingRun);
    bool rests = true;
    double e = 0;
    for (int b = r * kRestingRun; rests && b < end; ++b) {
      if (B.state[b] == kBroken) continue;
      rests = resting[B.i[b]] && resting[B.j[b]];
      e += B.energy0[b];  // in bond order, as bond_forces adds a sleeping bond's
    }
    s.run_rests[r] = rests;
    s.run_energy[r] = rests ? e : 0;
  }
}

RestChange mark_fringe(const Bonds& B, const PairList& L, SleepState& s) {
  const int n = static_cast<int>(s.asleep.size());
  uint8_t* touched = s.wake.data();  // 1 = a sleeper with an awake neighbour (all 0 before)
  const uint8_t* asleep = s.asleep.data();
  const int32_t* awake = s.awake_list.data();
  const int na = static_cast<int>(s.awake_list.size());
#pragma omp parallel for schedule(static)
  for (int a = 0; a < na; ++a)
    for_each_neighbour(B, L, s, awake[a], [&](int k) {
      if (asleep[k]) {
#pragma omp atomic write
        touched[k] = 1;
      }
    });
  bool changed = false, grew = false;
#pragma omp parallel for schedule(static) reduction(|| : changed, grew)
  for (int i = 0; i < n; ++i) {
    const uint8_t rests = asleep[i] && !touched[i];
    touched[i] = 0;
    if (rests == s.resting[i]) continue;
    changed = true;
    s.resting[i] = rests;
    if (rests) {
      grew = true;  // its runs may rest now: marked again in full below
      continue;
    }
    for (int e = s.bonds.start[i]; e < s.bonds.start[i + 1]; ++e) {  // its bonds' runs move
      uint8_t& run = s.run_rests[s.bonds.bond[e] / kRestingRun];
#pragma omp atomic write
      run = 0;
    }
    if (!s.pair_run_rests.empty())  // and its contact pairs' runs
      for (int e = L.incidence.start[i]; e < L.incidence.start[i + 1]; ++e) {
        uint8_t& run = s.pair_run_rests[L.incidence.item[e] / kRestingRun];
#pragma omp atomic write
        run = 0;
      }
  }
  s.stale = false;
  if (changed) list_forced(s);
  if (grew) rest_bond_runs(B, s);
  return {changed, grew};
}

WakeResult wake_pass(const Particles& P, const Bonds& B, const PairList& L, const SleepRules& r,
                     const ShipPose* pose, SleepState& s) {
  const int n = P.size();
  const int sleeping = n - s.awake;
  ++s.steps;
  if (sleeping == 0) {  // nothing to wake, and nothing rests
    s.awake_sum += 1.0;
    s.stale = false;
    return {};
  }
  const double v2 = r.speed * r.speed;
  uint8_t* wake = s.wake.data();
  const uint8_t* asleep = s.asleep.data();
  // Whichever side is smaller looks at its neighbours; both mark the same spheres.
  if (sleeping <= s.awake) {
    // Each sleeping sphere looks for a disturbing neighbour.
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
      if (!asleep[i]) continue;
      bool hit = false;
      for_each_neighbour(B, L, s, i,
                         [&](int k) { hit = hit || (!asleep[k] && disturbs(P, k, v2)); });
      if (hit) wake[i] = 1;
    }
  } else {
    // Each disturbing sphere marks its sleeping neighbours. Several may mark the same one:
    // each writes 1, atomically, so the marks do not depend on the threads' order.
    const int32_t* awake = s.awake_list.data();
    const int na = static_cast<int>(s.awake_list.size());
#pragma omp parallel for schedule(static)
    for (int a = 0; a < na; ++a) {
      const int j = awake[a];
      if (!disturbs(P, j, v2)) continue;
      for_each_neighbour(B, L, s, j, [&](int k) {
        if (asleep[k]) {
#pragma omp atomic write
          wake[k] = 1;
        }
      });
    }
  }
  {
    // The fringe's forces, computed in full by the last step (a sphere that fell asleep since
    // is still among them, with the forces it passed the sleep check with).
    const int32_t* forced = s.force_list.data();
    const int nf = static_cast<int>(s.force_list.size());
    const double a = r.accel;
#pragma omp parallel for schedule(static)
    for (int k = 0; k < nf; ++k) {
      const int i = forced[k];
      if (asleep[i] && pressed(P, i, a)) wake[i] = 1;
    }
  }
  int woken = 0;
  const WorldBox zone = zone_world_box(r, pose);
#pragma omp parallel for schedule(static) reduction(+ : woken)
  for (int i = 0; i < n; ++i) {
    if (!s.asleep[i]) continue;
    if (wake[i] || P.broken[i] > 0 || (zone.holds(P.pos[i]) && in_hull_zone(r, pose, P.pos[i]))) {
      s.asleep[i] = 0, s.quiet[i] = 0;
      ++woken;
    }
    wake[i] = 0;
  }
  s.awake += woken;
  WakeResult out{woken, {}};
  if (woken > 0) list_awake(s);
  if (woken > 0 || s.stale) out.rest = mark_fringe(B, L, s);
  s.awake_sum += static_cast<double>(s.awake) / n;
  return out;
}

double sleep_pass(Particles& P, const Bonds& B, const SleepRules& r, const ShipPose* pose,
                  SleepState& s) {
  const int n = P.size();
  const double v2 = r.speed * r.speed, a = r.accel;
  double removed = 0;
  int fell = 0;
#pragma omp parallel for schedule(static) reduction(+ : removed, fell)
  for (int i = 0; i < n; ++i) {
    if (s.asleep[i]) continue;
    bool quiet = !(P.flags[i] & kFixed) && P.broken[i] == 0 && !moving(P, i, v2);
    if (quiet) {
      const double m = P.mass[i], I = P.inertia[i], ri = P.radius[i];
      quiet =
          norm2(P.force[i]) < (m * a) * (m * a) && norm2(P.torque[i]) * ri * ri < (I * a) * (I * a);
    }
    for (int e = s.bonds.start[i]; quiet && e < s.bonds.start[i + 1]; ++e) {
      const int b = s.bonds.bond[e];
      const int k = B.i[b] == i ? B.j[b] : B.i[b];
      quiet = B.state[b] == kIntact && P.broken[k] == 0;
    }
    if (quiet) quiet = !in_hull_zone(r, pose, P.pos[i]);
    if (!quiet) {
      s.quiet[i] = 0;
      continue;
    }
    if (++s.quiet[i] < kQuietChecks) continue;
    removed += 0.5 * (P.mass[i] * norm2(P.vel[i]) + P.inertia[i] * norm2(P.omega[i]));
    P.vel[i] = P.omega[i] = Vec3{};
    s.asleep[i] = 1;
    ++fell;
  }
  s.awake -= fell;
  if (fell > 0) list_awake(s), s.stale = true;
  return removed;
}

int awake_now(const SleepState& s, int n) {
  return s.asleep.empty() ? n : s.awake;
}

double mean_awake_fraction(const SleepState& s) {
  return s.steps > 0 ? s.awake_sum / static_cast<double>(s.steps) : 1.0;
}

}  // namespace icedem
