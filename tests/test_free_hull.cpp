// The ship as a body (issue 16): hydrostatics of a clipped mesh against the closed forms of a
// box, and the free hull's motions in calm water against the oscillator and balance they must
// follow. Box: L = 20 m, B = 8 m, depth 6 m, keel at z = 0, centred on x and y.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/mat3.h"
#include "geometry/ice_cover.h"
#include "geometry/mesh.h"
#include "mesh_helpers.h"
#include "run_helpers.h"
#include "scene/scene.h"
#include "ship/free_hull.h"
#include "ship/hydrostatics.h"
#include "ship/propulsion.h"
#include "sim/simulation.h"

namespace icedem {
namespace {

constexpr double kL = 20, kB = 8, kD = 6;
constexpr double kRho = 1025, kG = 9.81;

TriMesh box_hull() {
  return test::box({-kL / 2, -kB / 2, 0}, {kL / 2, kB / 2, kD});
}

// Upright at draft T: V = L B T, KB = T / 2, A_wp = L B, I_xx = L B^3 / 12, I_yy = B L^3 / 12,
// S = L B + 2 (L + B) T. Exact for the box: the tolerances are rounding.
TEST(Hydrostatics, UprightBoxGivesItsVolumeCentreAndWaterPlaneExactly) {
  const TriMesh m = box_hull();
  for (double T : {1.0, 3.0, 5.5}) {
    const Submerged s = submerged(m, Mat3{}, {}, T);
    EXPECT_NEAR(s.volume, kL * kB * T, 1e-9 * kL * kB * T) << T;
    EXPECT_NEAR(s.centre.z, T / 2, 1e-12 * kD) << T;
    EXPECT_NEAR(s.centre.x, 0, 1e-12 * kL) << T;
    EXPECT_NEAR(s.area, kL * kB, 1e-9 * kL * kB) << T;
    EXPECT_NEAR(s.inertia_xx, kL * kB * kB * kB / 12, 1e-9 * kL * kB * kB * kB) << T;
    EXPECT_NEAR(s.inertia_yy, kB * kL * kL * kL / 12, 1e-9 * kB * kL * kL * kL) << T;
    EXPECT_NEAR(s.wetted_area, kL * kB + 2 * (kL + kB) * T, 1e-9 * kL * kB) << T;
  }
  EXPECT_NEAR(draft_for_volume(m, kL * kB * 2.4), 2.4, 1e-8 * kD);
}

// Heeled by phi about the water line's centre, a wall-sided hull keeps its volume and its
// centre of buoyancy moves so that the righting arm about a point on the centre line at height
// KG is GZ = sin(phi) (GM + BM tan^2(phi) / 2) (the wall-sided formula, exact while neither
// deck edge nor bilge leaves the wall sides: tan(phi) < 2 min(T, D - T) / B).
TEST(Hydrostatics, HeeledBoxFollowsTheWallSidedFormulaAtAnyAngle) {
  const TriMesh m = box_hull();
  const double T = 3, kg = 2;
  const double V = kL * kB * T, kb = T / 2, bm = kB * kB / (12 * T), gm = kb + bm - kg;
  for (double phi : {0.02, 0.2, 0.5}) {
    // Turn about the ship's x axis through the water line's centre (0, 0, T).
    const Mat3 R = rotation_vector({phi, 0, 0});
    const Vec3 origin = Vec3{0, 0, 0} - R * Vec3{0, 0, T};  // puts (0, 0, T) at the world origin
    const Submerged s = submerged(m, R, origin, 0);
    EXPECT_NEAR(s.volume, V, 1e-9 * V) << phi;
    const Vec3 g = origin + R * Vec3{0, 0, kg};
    // Righting arm: horizontal distance from G to the vertical through B, positive restoring.
    const double gz = -(s.centre.y - g.y);
    const double expected = std::sin(phi) * (gm + 0.5 * bm * std::tan(phi) * std::tan(phi));
    EXPECT_NEAR(gz, expected, 1e-9 * kB) << phi;
  }
}

// ITTC 1957 at one point, worked by hand: v = 5 m/s, L = 100 m, nu = 1.83e-6 m^2/s gives
// Re = 2.7322e8, C_F = 0.075 / (log10 Re - 2)^2 = 1.8104e-3; with S = 2500 m^2, k = 0.2:
// R = 1.2 C_F 1/2 rho S v^2 = 69.58 kN (printed to 4 digits: tolerance 1e-3).
TEST(Propulsion, OpenWaterResistanceIsTheIttc1957LineWithItsFormFactor) {
  const OpenWater ow{kRho, 1.83e-6, 2500, 100, 0.2};
  EXPECT_NEAR(open_water_resistance(ow, 5.0), 69.58e3, 1e-3 * 69.58e3);
  EXPECT_NEAR(open_water_resistance(ow, -5.0), -open_water_resistance(ow, 5.0), 1e-9);
  EXPECT_EQ(open_water_resistance(ow, 0.0), 0.0);
  // Thrust from power is eta P / v above the speed where that equals the bollard pull.
  Thrust t;
  t.mode = Thrust::Mode::kPower, t.power = 1e6, t.efficiency = 0.5, t.bollard_pull = 2e5;
  EXPECT_DOUBLE_EQ(thrust_at(t, 0.0, 0.0), 2e5);
  EXPECT_DOUBLE_EQ(thrust_at(t, 1.0, 0.0), 2e5);  // 5e5 / 1 > cap
  EXPECT_DOUBLE_EQ(thrust_at(t, 5.0, 0.0), 1e5);
  // The FSICR bollard pull: 0.78 (P D)^(2/3) kN = 0.78 (13200 x 5)^(2/3) = 0.78 x 1633.2 kN.
  EXPECT_NEAR(bollard_pull_estimate(13.2e6, 5.0), 0.78 * 1633.2e3, 1e2);
}

// A thrust table is interpolated linearly and held at its ends; a schedule holds each thrust
// from its time to the next, with none before the first; malformed text is refused saying
// which entry.
TEST(Propulsion, ThrustTableInterpolatesAndScheduleHoldsEachEntry) {
  Thrust table;
  table.mode = Thrust::Mode::kTable;
  ASSERT_EQ(parse_pairs("0:1000, 2:600 ,4:200", &table.x, &table.y), "");
  EXPECT_DOUBLE_EQ(thrust_at(table, -1.0, 0), 1000);
  EXPECT_DOUBLE_EQ(thrust_at(table, 1.0, 0), 800);
  EXPECT_DOUBLE_EQ(thrust_at(table, 3.5, 0), 300);
  EXPECT_DOUBLE_EQ(thrust_at(table, 9.0, 0), 200);
  Thrust plan;
  plan.mode = Thrust::Mode::kSchedule;
  ASSERT_EQ(parse_pairs("1:5e3, 3:-2e3, 6:8e3", &plan.x, &plan.y), "");
  EXPECT_DOUBLE_EQ(thrust_at(plan, 0, 0.5), 0);
  EXPECT_DOUBLE_EQ(thrust_at(plan, 0, 1.0), 5e3);
  EXPECT_DOUBLE_EQ(thrust_at(plan, 0, 2.99), 5e3);
  EXPECT_DOUBLE_EQ(thrust_at(plan, 0, 3.0), -2e3);
  EXPECT_DOUBLE_EQ(thrust_at(plan, 0, 100), 8e3);
  std::vector<double> x, y;
  EXPECT_NE(parse_pairs("0:1, 0:2", &x, &y).find("entry 2"), std::string::npos);
  EXPECT_NE(parse_pairs("0:1, 2", &x, &y).find("expected two numbers"), std::string::npos);
  EXPECT_NE(parse_pairs("0:1x", &x, &y).find("entry 1"), std::string::npos);
  EXPECT_NE(parse_pairs("", &x, &y).find("no entries"), std::string::npos);
}

// A free box in calm water with one fixed sphere far away (the engine needs a particle).
struct FreeBox {
  Params p;
  TriMesh mesh = box_hull();
  explicit FreeBox(double dt) {
    p.ship.motion = "free";
    p.ship.speed = 0;
    p.ship.start_gap = 500;  // the sphere at the ice edge is 500 m ahead
    p.bond.enabled = false;
    p.contact.enabled = false;
    p.boundary.enabled = false;
    p.run.dt = dt;
  }
  Simulation make() const {
    Particles P;
    P.resize(1);
    set_sphere(P, 0, {0, 0, 0}, 1.0, 970);
    P.flags[0] |= kFixed;
    return Simulation(p, &mesh, std::move(P), Bonds{});
  }
};

// Times of the upward crossings of `level` by samples y(t), linearly interpolated.
std::vector<double> up_crossings(const std::vector<double>& t, const std::vector<double>& y,
                                 double level) {
  std::vector<double> out;
  for (size_t k = 1; k < y.size(); ++k)
    if (y[k - 1] < level && y[k] >= level)
      out.push_back(t[k - 1] + (t[k] - t[k - 1]) * (level - y[k - 1]) / (y[k] - y[k - 1]));
  return out;
}

// Undamped free heave: started 0.1 m deeper than its equilibrium, the box oscillates with
// the period 2 pi sqrt((m + a33) / (rho g A_wp)) (a33 = rho pi B A_wp / 8, the stated
// approximation). Wall-sided, so the spring is linear at any amplitude; velocity Verlet's
// period error is (w dt)^2 / 24, below 1e-6 at both steps; the crossings are interpolated to
// well below 1e-4 of the period. Tolerance 1e-4.
TEST(FreeHull, UndampedHeavePeriodIsTheMassOverTheWaterPlanesSpringAtTwoSteps) {
  for (double dt : {2e-3, 1e-3}) {
    FreeBox fb(dt);
    fb.p.ship.draft = 3.1;
    fb.p.ship.mass = kRho * kL * kB * 3.0;  // floats at T = 3.0
    fb.p.ship.heave_damping = 0;
    Simulation sim = fb.make();
    const HullBody& b = *sim.hull_body();
    EXPECT_NEAR(b.equilibrium_draft, 3.0, 1e-8);
    EXPECT_NEAR(b.added_mass.z, kRho * kPi / 8 * kB * kL * kB, 1e-6 * b.added_mass.z);
    const double period = 2 * kPi * std::sqrt((b.mass + b.added_mass.z) / (kRho * kG * kL * kB));
    std::vector<double> t, z;
    while (sim.time() < 4.2 * period) {
      sim.step();
      t.push_back(sim.time()), z.push_back(sim.ship_motion().heave);
    }
    const std::vector<double> up = up_crossings(t, z, 0.1);  // about the equilibrium, 0.1 up
    ASSERT_GE(up.size(), 4u);
    const double measured = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
    EXPECT_NEAR(measured, period, 1e-4 * period) << "dt " << dt;
    // Undamped: the amplitude stays 0.1 m (the largest rise above equilibrium).
    double top = -1;
    for (double v : z) top = std::max(top, v - 0.1);
    EXPECT_NEAR(top, 0.1, 1e-4) << dt;
  }
}

// Damped heave with zeta = 0.2: the period is T0 / sqrt(1 - zeta^2) and each period the
// swing shrinks by exp(-2 pi zeta / sqrt(1 - zeta^2)) = 0.277; a hull of 0.8 of the mass the
// draft displaces settles where its displacement is its mass: the draft 2.4 m (the issue asks
// for 1 %; after 8 periods the 0.6 m swing has shrunk to 0.277^8 of itself, 2e-5 m, so the
// tolerance is 1e-4 of the draft).
TEST(FreeHull, ReleasedHullSettlesToTheDraftWhereItsDisplacementIsItsMass) {
  FreeBox fb(2e-3);
  fb.p.ship.draft = 3.0;
  fb.p.ship.mass = 0.8 * kRho * kL * kB * 3.0;
  Simulation sim = fb.make();
  const HullBody& b = *sim.hull_body();
  EXPECT_NEAR(b.equilibrium_draft, 2.4, 1e-8);
  const double w0 = std::sqrt(kRho * kG * kL * kB / (b.mass + b.added_mass.z)), zeta = 0.2;
  const double period = 2 * kPi / (w0 * std::sqrt(1 - zeta * zeta));
  std::vector<double> t, z;
  while (sim.time() < 8 * period) {
    sim.step();
    t.push_back(sim.time()), z.push_back(sim.ship_motion().heave);
  }
  // The origin rises 0.6 m to its new equilibrium.
  const double draft_end = 3.0 - z.back();
  EXPECT_NEAR(draft_end, 2.4, 1e-4 * 2.4);
  const std::vector<double> up = up_crossings(t, z, 0.6);
  ASSERT_GE(up.size(), 3u);
  EXPECT_NEAR(up[2] - up[1], period, 2e-3 * period);
  // Peaks above equilibrium, one period apart, shrink by the log decrement.
  auto peak_after = [&](double t0) {
    double best = -1;
    for (size_t k = 0; k < t.size(); ++k)
      if (t[k] > t0 && t[k] < t0 + period) best = std::max(best, z[k] - 0.6);
    return best;
  };
  const double ratio = peak_after(up[1]) / peak_after(up[0]);
  EXPECT_NEAR(ratio, std::exp(-2 * kPi * zeta / std::sqrt(1 - zeta * zeta)), 0.01);
}

// The body on its own (the functions the Simulation calls), for motions a test cannot start
// by keys: a pitch or a heel. Returns the body after `seconds` at step dt.
struct BodyRun {
  HullBody b;
  HullBodyState s;
  TriMesh mesh = box_hull();
  std::vector<Vec3> scratch;
  BodyRun(Params p) {
    p.ship.motion = "free";
    b = make_hull_body(mesh, p);
    s = initial_state(b, {0, 0, -b.equilibrium_draft}, p.ship.speed);
  }
  template <class Sample>
  void run(double seconds, double dt, const Vec3& ice_moment, Sample sample) {
    evaluate_forces(b, mesh, {}, ice_moment, 0.0, s, scratch);
    for (double t = 0; t < seconds; t += dt) {
      kick(b, s, 0.5 * dt);
      drift(b, s, dt);
      evaluate_forces(b, mesh, {}, ice_moment, t + dt, s, scratch);
      kick(b, s, 0.5 * dt);
      sample(t + dt, s);
    }
  }
};

Params box_params(double cg_z) {
  Params p;
  p.ship.draft = 3.0;
  p.ship.speed = 0;
  p.ship.cg_z = cg_z;
  return p;
}

// Undamped free pitch of the box pitched 0.005 rad about G (on the water plane's centre, so
// heave is not excited to first order): the period is 2 pi sqrt((I_yy + a55) / (rho g V GM_L))
// with GM_L = KB + I_wp,yy / V - KG. The coupling left is second order in the angle (1e-5).
TEST(FreeHull, UndampedPitchPeriodFollowsTheLongitudinalMetacentricHeight) {
  Params p = box_params(3.0);
  p.ship.pitch_damping = 0;
  BodyRun r(p);
  const double V = kL * kB * 3, gml = 1.5 + kB * kL * kL * kL / 12 / V - 3.0;
  EXPECT_NEAR(r.b.gm_longitudinal, gml, 1e-9 * gml);
  const double period =
      2 * kPi * std::sqrt((r.b.inertia.y + r.b.added_inertia.y) / (kRho * kG * V * gml));
  r.s.rot = rotation_vector({0, 0.005, 0});
  std::vector<double> t, th;
  r.run(4.2 * period, period / 2000, {}, [&](double time, const HullBodyState& s) {
    t.push_back(time), th.push_back(attitude(s.rot).pitch);
  });
  const std::vector<double> up = up_crossings(t, th, 0.0);
  ASSERT_GE(up.size(), 4u);
  EXPECT_NEAR((up.back() - up.front()) / static_cast<double>(up.size() - 1), period, 1e-4 * period);
}

// A box heeled by a steady moment M about its x axis comes to rest (roll damped at 0.5 of
// critical) at the angle where the righting moment rho g V GZ(phi) balances it; for a small
// angle GZ = GM phi (within 1 % at 0.02 rad: the wall-sided term BM phi^2 / 2 is 0.03 % of GM),
// and at 0.3 rad the wall-sided GZ of the test above (0.1 %).
TEST(FreeHull, BoxHeeledByAKnownMomentTakesTheAngleItsMetacentricHeightGives) {
  const double kg = 2.0, V = kL * kB * 3, bm = kB * kB / 36, gm = 1.5 + bm - kg;
  for (double phi : {0.02, 0.3}) {
    Params p = box_params(kg);
    p.ship.roll_damping = 0.5;
    BodyRun r(p);
    EXPECT_NEAR(r.b.gm_transverse, gm, 1e-9);
    const double gz = std::sin(phi) * (gm + 0.5 * bm * std::tan(phi) * std::tan(phi));
    const double M = kRho * kG * V * gz;
    const double period =
        2 * kPi * std::sqrt((r.b.inertia.x + r.b.added_inertia.x) / (kRho * kG * V * gm));
    double roll = 0;
    r.run(30 * period, period / 500, {M, 0, 0},
          [&](double, const HullBodyState& s) { roll = attitude(s.rot).roll; });
    const double small_angle = M / (kRho * kG * V * gm);
    if (phi < 0.1) {
      EXPECT_NEAR(roll, small_angle, 0.01 * small_angle);
    }
    EXPECT_NEAR(roll, phi, 1e-3 * phi) << "wall-sided";
  }
}

// A centre of gravity so high that the box capsizes (GM_T = KB + BM - KG = 1.5 + 1.78 - 5 < 0 at
// the 3 m draft) is refused naming ship.cg_z, as is a box heavier than its whole volume of water.
TEST(FreeHull, UnstableOrSinkingBodyIsRefusedNamingTheKey) {
  const TriMesh mesh = box_hull();
  Params p = box_params(5.0);
  try {
    make_hull_body(mesh, p);
    ADD_FAILURE() << "a capsizing hull was accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key, "ship.cg_z");
    EXPECT_NE(std::string(e.what()).find("capsizes"), std::string::npos) << e.what();
  }
  p = box_params(3.0);
  p.ship.mass = 1.01 * kRho * kL * kB * kD;
  try {
    make_hull_body(mesh, p);
    ADD_FAILURE() << "a sinking hull was accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key, "ship.mass");
  }
}

// Constant thrust in open water: from rest the box speeds up to where T = R_ow(v). With R_ow
// ~ v^2 the speed is v* tanh(t / tau'), tau' = (m + a11) v* / T, so after 12 of the test's tau
// = tau' / 2 the gap is 2 exp(-12) = 1.2e-5 of v* (C_F's slow fall with Re changes that little);
// tolerance 1e-4.
TEST(FreeHull, ConstantThrustInOpenWaterReachesTheSpeedWhereThrustIsTheResistance) {
  Params p = box_params(3.0);
  p.ship.thrust = 2000;
  BodyRun r(p);
  double lo = 0, hi = 10;  // R_ow(v*) = T by bisection
  while (hi - lo > 1e-9)
    (open_water_resistance(r.b.open_water, 0.5 * (lo + hi)) < 2000 ? lo : hi) = 0.5 * (lo + hi);
  const double v_star = 0.5 * (lo + hi);
  const double tau = (r.b.mass + r.b.added_mass.x) * v_star / (2 * 2000);
  double u = 0, y = 0;
  r.run(12 * tau, 0.05, {}, [&](double, const HullBodyState& s) {
    u = transpose_times(s.rot, s.velocity).x, y = s.position.y;
  });
  EXPECT_NEAR(u, v_star, 1e-4 * v_star);
  EXPECT_NEAR(y, 0, 1e-9);  // the thrust is along the centre line: no sway
}

// The 10 m test hull at 1.5 m/s in open water: one fixed sphere 500 m ahead (the engine needs
// a particle), no bonds, contacts or boundary.
struct OpenWaterHull {
  TriMesh mesh = load_mesh(test::source("assets/hulls/small-icebreaker.obj"));
  Params p;
  explicit OpenWaterHull(double dt) {
    p.ship.draft = 0.9;
    p.ship.speed = 1.5;
    p.ship.start_gap = 500;
    p.bond.enabled = false;
    p.contact.enabled = false;
    p.boundary.enabled = false;
    p.run.dt = dt;
  }
  Simulation make(const Params& q) const {
    Particles P;
    P.resize(1);
    set_sphere(P, 0, {0, 0, 0}, 1.0, 970);
    P.flags[0] |= kFixed;
    return Simulation(q, &mesh, std::move(P), Bonds{});
  }
};

// With no ice and the thrust that holds ship.speed in open water (a free scene's default),
// the free hull keeps the kinematic hull's path: the same position, upright and on course.
// The forces balance to the equilibrium draft's bisection (1e-9 of the depth), so the paths
// agree to micrometres over 60 s.
TEST(FreeHull, WithoutIceTheHoldingThrustReproducesTheKinematicPath) {
  const OpenWaterHull w(2e-3);
  auto make = [&](const char* motion) {
    Params q = w.p;
    q.ship.motion = motion;
    return w.make(q);
  };
  Simulation kin = make("kinematic"), fre = make("free");
  EXPECT_GT(fre.hull_body()->thrust.thrust, 0);
  while (kin.time() < 60) kin.step(), fre.step();
  const Vec3 a = kin.ship_position(kin.time()), b = fre.ship_position(fre.time());
  EXPECT_NEAR(b.x, a.x, 1e-5) << "travel " << a.x;
  EXPECT_NEAR(b.y, a.y, 1e-6);
  EXPECT_NEAR(b.z, a.z, 1e-6);
  const ShipMotion m = fre.ship_motion();
  EXPECT_NEAR(m.speed, 1.5, 1e-7);
  EXPECT_NEAR(m.pitch, 0, 1e-7);
  EXPECT_NEAR(m.roll, 0, 1e-9);
  EXPECT_NEAR(m.yaw, 0, 1e-9);
  EXPECT_NEAR(fre.stem_travel_now(), kin.stem_travel_now(), 1e-5);
}

// A turning course (ship.turn_radius = R, to port): the autopilot turns the heading at U / R,
// U the speed over ground, so once its transient has gone (critically damped with a 30 s
// period: e^(-w t) (1 + w t) < 1e-4 after 60 s) G's path has the curvature 1 / R at any speed,
// whatever drift angle the sway lift and drag settle at. The circle fitted to G's track from 60
// to 150 s (a half turn at 1.5 m/s) has radius R; the tolerance, 1 %, covers the slow change of
// the drift angle as the ship slows in the turn (its holding thrust is the straight course's)
// and the heading's lag, which changes as the yaw drag the autopilot works against does.
TEST(FreeHull, TurningCourseKeepsCentreOfGravityOnTheCircleOfTheTurnRadius) {
  OpenWaterHull w(4e-3);
  w.p.ship.motion = "free";
  for (const double radius : {40.0, -60.0}) {
    w.p.ship.turn_radius = radius;
    Simulation sim = w.make(w.p);
    // Kasa's algebraic circle fit: x^2 + y^2 + D x + E y + F = 0 by least squares.
    double a[3][4] = {};
    double path = 0;  // G's distance over ground, from its positions step by step
    Vec3 last = sim.hull_body_state()->position;
    while (sim.time() < 150) {
      sim.step();
      const Vec3 g = sim.hull_body_state()->position;
      path += std::hypot(g.x - last.x, g.y - last.y), last = g;
      if (sim.time() < 60) continue;
      const double row[4] = {g.x, g.y, 1, -(g.x * g.x + g.y * g.y)};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) a[i][j] += row[i] * row[j];
    }
    for (int i = 0; i < 3; ++i)  // Gauss-Jordan on the normal equations
      for (int k = 0; k < 3; ++k) {
        if (k == i) continue;
        const double f = a[k][i] / a[i][i];
        for (int j = 0; j < 4; ++j) a[k][j] -= f * a[i][j];
      }
    const double D = a[0][3] / a[0][0], E = a[1][3] / a[1][1], F = a[2][3] / a[2][2];
    const double fitted = std::sqrt(D * D / 4 + E * E / 4 - F);
    const HullBodyState& hb = *sim.hull_body_state();
    const Vec3 v_body = transpose_times(hb.rot, hb.velocity);
    std::printf("[turn] R %+.0f m: fitted %.3f m, speed %.3f m/s, drift angle %.2f deg\n", radius,
                fitted, v_body.x, std::atan2(-v_body.y, v_body.x) * 180 / kPi);
    EXPECT_NEAR(fitted, std::abs(radius), 0.01 * std::abs(radius)) << "R " << radius;
    // Turning to port (R > 0), the centre lies to port (+y) of the start; to starboard, -y.
    EXPECT_GT(-E / 2 * radius, 0) << "R " << radius;
    EXPECT_GT(sim.ship_motion().speed, 0.5) << "R " << radius;
    // The stages' travel on a turning course is the distance over ground past the ice edge:
    // the chords of 37 500 steps against the arc the body integrates agree to far below 1e-6.
    EXPECT_NEAR(sim.stem_travel_now() + 500, path, 1e-6 * path) << "R " << radius;
  }
}

// The box, free at 1 m/s under the thrust that holds 1 m/s in open water, pushes a floating
// bonded plate (4 m x 12 m x 0.4 m, one layer of 0.4 m spheres, bonds too strong to break, no
// boundary) ahead of it. The spheres feel no water drag here, so the only horizontal forces from
// outside the hull-plate pair are the hull's thrust and open-water resistance: the x momentum (m +
// a11) v_hull + sum m_i v_i changes by their impulse alone. Contact forces are equal and opposite
// within one step, so the balance closes to rounding; the tolerance, 1e-4 of the hull's momentum,
// is 0.6 % of what the plate gains. The box's front is vertical and G is on the water line, so the
// push at the water line does not pitch it (and so does not mix surge with heave's other added
// mass): asserted too.
TEST(FreeHull, HullPushingAFloatingPlateConservesMomentumWithItsThrustAndResistance) {
  const TriMesh mesh = box_hull();
  Params p;
  p.ship.motion = "free";
  p.ship.draft = 3.0;
  p.ship.speed = 1.0;
  p.ship.start_gap = 0.05;
  p.ice.length = 4;
  p.ice.width = 12;
  p.ice.thickness = 0.4;
  p.ice.particle_diameter = 0.4;  // one layer: 300 spheres
  p.bond.strength = p.bond.shear_strength = 1e9;
  p.boundary.enabled = false;
  p.water.drag_coefficient = 0;
  p.water.rotational_drag = 0;
  p.run.duration = 1.0;
  Simulation sim(p, &mesh);
  const HullBody& b = *sim.hull_body();
  const double M = b.mass + b.added_mass.x;
  auto momentum = [&]() {
    double sum = M * sim.hull_body_state()->velocity.x;
    const Particles& P = sim.particles();
    for (int i = 0; i < P.size(); ++i) sum += P.mass[i] * P.vel[i].x;
    return sum;
  };
  auto net = [&]() { return sim.hull_body_state()->thrust - sim.hull_body_state()->open_water; };
  const double p0 = momentum();
  double impulse = 0, f_prev = net(), plate0 = p0 - M * 1.0, max_pitch = 0, max_heave_speed = 0;
  while (sim.time() < p.run.duration) {
    sim.step();
    const double f = net();
    impulse += 0.5 * (f_prev + f) * sim.dt();  // the two half kicks of the step
    f_prev = f;
    max_pitch = std::max(max_pitch, std::abs(sim.ship_motion().pitch));
    max_heave_speed = std::max(max_heave_speed, std::abs(sim.hull_body_state()->velocity.z));
  }
  const double plate = momentum() - M * sim.hull_body_state()->velocity.x - plate0;
  EXPECT_EQ(sim.bonds_broken(), 0);
  // The plate was pushed: it gained at least half of its share of a perfectly inelastic push,
  // m_plate v0 M / (M + m_plate) (it is still being pushed at the end).
  double m_plate = 0;
  for (int i = 0; i < sim.particles().size(); ++i) m_plate += sim.particles().mass[i];
  EXPECT_GT(plate, 0.5 * m_plate * 1.0 * M / (M + m_plate));
  EXPECT_NEAR(momentum() - p0, impulse, 1e-4 * M * 1.0);
  // Below 1e-3 rad the surge-heave mixing, theta (a33 - a11) |v_z|, stays under a tenth of the
  // tolerance for heave speeds under 5e-3 m/s (asserted too: the push barely heaves it).
  EXPECT_LT(max_pitch, 1e-3);
  EXPECT_LT(max_heave_speed, 5e-3);
}

}  // namespace
}  // namespace icedem
