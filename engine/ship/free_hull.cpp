#include "ship/free_hull.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "model/hull_contact.h"
#include "scene/scene.h"
#include "ship/hydrostatics.h"

namespace icedem {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

double wrap_angle(double a) {  // to (-pi, pi]
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

}  // namespace

HullBody make_hull_body(const TriMesh& mesh, const Params& p) {
  const ShipParams& sp = p.ship;
  HullBody b;
  const double rho = p.water.density;
  b.gravity = p.run.gravity;
  b.rho_g = rho * b.gravity;
  b.level = p.water.level;
  const Mat3 upright;
  const Vec3 keel{};
  const Submerged at_draft = submerged(mesh, upright, keel, sp.draft);
  b.mass = sp.mass > 0 ? sp.mass : rho * at_draft.volume;
  if (!(b.mass > 0))
    throw SceneError("key 'ship.draft' = " + num(sp.draft) +
                         " m: the hull displaces nothing there, so ship.mass = 0 (the "
                         "displacement at the draft) gives no ship; set ship.mass or the draft",
                     "ship.draft");
  try {
    b.equilibrium_draft = draft_for_volume(mesh, b.mass / rho);
  } catch (const MeshError& e) {
    throw SceneError(std::string("key 'ship.mass' = ") + num(b.mass) + " kg: " + e.what(),
                     "ship.mass");
  }
  const Submerged eq = submerged(mesh, upright, keel, b.equilibrium_draft);
  b.cg = {eq.centre.x + sp.cg_ahead_of_cb, 0, sp.cg_z > 0 ? sp.cg_z : b.equilibrium_draft};
  // The hull contact's inside test (model/hull_contact.h), in the ship frame (pose at rest).
  if (!inside_hull(make_hull_geometry(mesh, 1.0), ShipPose{}, b.cg))
    throw SceneError("keys 'ship.cg_ahead_of_cb' = " + num(sp.cg_ahead_of_cb) +
                         " m and 'ship.cg_z' = " + num(sp.cg_z) + " m: the centre of gravity (" +
                         num(b.cg.x) + ", 0, " + num(b.cg.z) +
                         ") m, ship frame, lies outside "
                         "the hull",
                     sp.cg_z > 0 ? "ship.cg_z" : "ship.cg_ahead_of_cb");
  const WaterlineExtent wl = waterline_extent(mesh, b.equilibrium_draft);
  const double L = wl.x_max - wl.x_min, B = 2 * wl.half_beam, T = b.equilibrium_draft;
  const double V = eq.volume;
  b.waterplane_area = eq.area;
  const double kb = eq.centre.z, kg = b.cg.z;
  b.gm_transverse = kb + eq.inertia_xx / V - kg;
  b.gm_longitudinal = kb + eq.inertia_yy / V - kg;
  if (!(b.gm_transverse > 0))
    throw SceneError("key 'ship.cg_z' = " + num(kg) +
                         " m: the ship capsizes, GM_T = KB + BM - KG = " + num(b.gm_transverse) +
                         " m <= 0 (KB " + num(kb) + " m, BM " + num(eq.inertia_xx / V) +
                         " m); lower the centre of gravity",
                     "ship.cg_z");
  const double m = b.mass;
  b.inertia = {m * std::pow(sp.gyradius_roll * B, 2), m * std::pow(sp.gyradius_pitch * L, 2),
               m * std::pow(sp.gyradius_yaw * L, 2)};
  // Added mass (README "The ship as a body"): surge 5 % of the mass; sway a vertical plate of
  // the draft's depth at the free surface, rho pi T^2 / 2 per metre; heave a half circle of
  // the waterline beam per metre, rho pi B^2 / 8, over the water plane (B A_wp for int B^2
  // dx), and pitch the same over its second moment; roll 20 % of the dry inertia; yaw the
  // sway's over L^2 / 12.
  const double a22 = rho * kPi * T * T / 2 * L;
  b.added_mass = {0.05 * m, a22, rho * kPi / 8 * B * eq.area};
  b.added_inertia = {0.2 * b.inertia.x, rho * kPi / 8 * B * eq.inertia_yy, a22 * L * L / 12};
  // Linear damping as fractions of critical of the calm-water oscillators.
  const double k33 = b.rho_g * eq.area, k44 = b.rho_g * V * b.gm_transverse,
               k55 = b.rho_g * V * std::max(b.gm_longitudinal, 0.0);
  b.heave_damping = 2 * sp.heave_damping * std::sqrt(k33 * (m + b.added_mass.z));
  b.rot_damping = {2 * sp.roll_damping * std::sqrt(k44 * (b.inertia.x + b.added_inertia.x)),
                   2 * sp.pitch_damping * std::sqrt(k55 * (b.inertia.y + b.added_inertia.y)), 0};
  // Cross-flow drag of the underwater lateral plane, C_D = 1 (a flat plate broadside).
  b.sway_drag = 0.5 * rho * 1.0 * L * T;
  b.yaw_drag = 0.5 * rho * 1.0 * T * std::pow(L, 4) / 32;  // int |x| x^2 dx over +-L/2
  // Lift in sway: the underwater hull as a wing of span T reflected in the free surface (span
  // 2 T, half of its lift on the real half), Jones' low-aspect-ratio lift L = (pi / 4) rho U^2
  // b^2 alpha halved, with alpha = v / U: F_y = -(pi / 2) rho T^2 U v. This is the leading
  // term of Clarke's slender-body Y'_v = -pi (T / L)^2 (Clarke, Gedling and Hine 1983); its
  // yaw moment (the destabilising Munk moment) is left to the autopilot.
  b.sway_lift = 0.5 * kPi * rho * T * T;
  b.curvature = sp.turn_radius != 0 ? 1 / sp.turn_radius : 0;
  const double izz = b.inertia.z + b.added_inertia.z, wn = 2 * kPi / sp.heading_period;
  b.heading_gain = izz * wn * wn;
  b.heading_damping = 2 * izz * wn;  // critically damped
  b.open_water = {rho, p.water.kinematic_viscosity, eq.wetted_area, L, sp.form_factor};
  // One propulsion (scene/keys.cpp validate refuses two); tables were checked there too.
  if (!sp.thrust_table.empty() || !sp.thrust_schedule.empty()) {
    const bool table = !sp.thrust_table.empty();
    b.thrust.mode = table ? Thrust::Mode::kTable : Thrust::Mode::kSchedule;
    const std::string why =
        parse_pairs(table ? sp.thrust_table : sp.thrust_schedule, &b.thrust.x, &b.thrust.y);
    if (!why.empty()) throw SceneError(why, table ? "ship.thrust_table" : "ship.thrust_schedule");
  } else if (sp.power > 0) {
    b.thrust.mode = Thrust::Mode::kPower;
    b.thrust.power = sp.power;
    b.thrust.efficiency = sp.propulsive_efficiency;
    b.thrust.bollard_pull = sp.bollard_pull > 0
                                ? sp.bollard_pull
                                : bollard_pull_estimate(sp.power, sp.propeller_diameter);
  } else {
    // A constant thrust: the one given, or the one that holds ship.speed in open water.
    b.thrust.thrust = sp.thrust > 0 ? sp.thrust : open_water_resistance(b.open_water, sp.speed);
  }
  return b;
}

HullBodyState initial_state(const HullBody& b, const Vec3& origin, double speed) {
  HullBodyState s;
  s.position = origin + b.cg;
  s.velocity = {speed, 0, 0};
  return s;
}

Vec3 origin_of(const HullBody& b, const HullBodyState& s) {
  return s.position - s.rot * b.cg;
}

Vec3 omega_world(const HullBodyState& s) {
  return s.rot * s.omega;
}

void evaluate_forces(const HullBody& b, const TriMesh& mesh, const Vec3& ice_force,
                     const Vec3& ice_moment_origin, double time, HullBodyState& s,
                     std::vector<Vec3>& scratch) {
  const Vec3 origin = origin_of(b, s);
  const Submerged sub = submerged(mesh, s.rot, origin, b.level, scratch);
  const Vec3 buoyancy{0, 0, b.rho_g * sub.volume};
  const Vec3 v_body = transpose_times(s.rot, s.velocity);
  s.thrust = thrust_at(b.thrust, v_body.x, time);
  s.open_water = open_water_resistance(b.open_water, v_body.x);
  const Vec3 water_body{
      s.thrust - s.open_water,
      -(b.sway_drag * std::abs(v_body.y) + b.sway_lift * std::abs(v_body.x)) * v_body.y, 0};
  Vec3 f = ice_force + buoyancy + s.rot * water_body;
  f.z += -b.mass * b.gravity - b.heave_damping * s.velocity.z;
  const Vec3 g_to_origin = origin - s.position;
  const Vec3 m_world =
      ice_moment_origin + cross(g_to_origin, ice_force) + cross(sub.centre - s.position, buoyancy);
  Vec3 m = transpose_times(s.rot, m_world);
  const double yaw_error = wrap_angle(attitude(s.rot).yaw - s.heading_ref);
  const double rate_ref = b.curvature * std::hypot(s.velocity.x, s.velocity.y);  // rad/s
  m.x -= b.rot_damping.x * s.omega.x;
  m.y -= b.rot_damping.y * s.omega.y;
  m.z -= b.yaw_drag * std::abs(s.omega.z) * s.omega.z + b.heading_gain * yaw_error +
         b.heading_damping * (s.omega.z - rate_ref);
  s.force = f;
  s.moment = m;
}

void kick(const HullBody& b, HullBodyState& s, double h) {
  Vec3 v = transpose_times(s.rot, s.velocity);
  const Vec3 f = transpose_times(s.rot, s.force);
  v.x += h * f.x / (b.mass + b.added_mass.x);
  v.y += h * f.y / (b.mass + b.added_mass.y);
  v.z += h * f.z / (b.mass + b.added_mass.z);
  s.velocity = s.rot * v;
  const Vec3 I = b.inertia + b.added_inertia;
  const Vec3 L{I.x * s.omega.x, I.y * s.omega.y, I.z * s.omega.z};
  const Vec3 torque = s.moment - cross(s.omega, L);  // Euler's equations, principal axes
  s.omega += Vec3{torque.x / I.x, torque.y / I.y, torque.z / I.z} * h;
}

void drift(const HullBody& b, HullBodyState& s, double dt) {
  const double ground = std::hypot(s.velocity.x, s.velocity.y) * dt;
  s.heading_ref += b.curvature * ground;
  s.travel += ground;
  s.position += s.velocity * dt;
  s.rot = orthonormalised(s.rot * rotation_vector(s.omega * dt));
}

}  // namespace icedem
