// The ship as a rigid body with six degrees of freedom (issue 16, ship.motion = "free").
//
// Forces on the hull, world frame, about its centre of gravity G:
//   gravity -m g e_z at G; buoyancy rho_w g V e_z at the centre of buoyancy, both from
//   ship/hydrostatics.h every step, so the restoring forces in heave, pitch and roll are the
//   mesh's own, at any angle;
//   the ice: minus the sum of the hull-contact forces on the spheres, and their moment;
//   thrust T(v) along the ship's x axis and open-water resistance R_ow(u) against its surge
//   speed (ship/propulsion.h);
//   the water's reaction to motion, as documented approximations (README "The ship as a
//   body"): added mass in every degree of freedom, linear damping in heave, pitch and roll as
//   fractions of critical, quadratic cross-flow drag in sway and yaw, and the hull's lift in
//   sway as a low-aspect-ratio wing (slender-body theory);
//   an autopilot's yaw moment holding the initial heading, or on a turning course
//   (ship.turn_radius) a heading that turns at U / R, so that G runs on a circle of radius R.
//
// Integration: the same velocity Verlet as the spheres (half kick, drift, forces, half kick),
// at the DEM's time step. The hull is 1e5 times heavier than a sphere: the contact's stable
// step depends on the reduced mass, which is the sphere's, so the hull does not shorten the
// step; and the hull's own fastest motion (heave, a period of seconds) is resolved by 1e4 and
// more steps per period, so its explicit integration is stable with a wide margin.
#pragma once
#include <string>
#include <vector>

#include "core/mat3.h"
#include "core/params.h"
#include "core/vec3.h"
#include "geometry/mesh.h"
#include "ship/propulsion.h"

namespace icedem {

// What the body is: derived once from the mesh and the ship.* keys.
struct HullBody {
  double mass = 0;             // kg
  Vec3 cg;                     // m, ship frame
  Vec3 inertia;                // kg m^2, dry, about G along the ship's axes (roll, pitch, yaw)
  Vec3 added_mass;             // kg, surge, sway, heave
  Vec3 added_inertia;          // kg m^2, roll, pitch, yaw
  Vec3 rot_damping;            // N m s, linear, roll and pitch (z unused)
  double heave_damping = 0;    // N s/m, linear
  double sway_drag = 0;        // N s^2/m^2: F_y = -sway_drag |v| v
  double yaw_drag = 0;         // N m s^2: M_z = -yaw_drag |r| r
  double sway_lift = 0;        // N s^2/m^2: F_y = -sway_lift |u| v, u the surge speed
  double curvature = 0;        // 1/m, the course: 1 / ship.turn_radius (> 0 to port), 0 straight
  double heading_gain = 0;     // N m / rad, the autopilot's stiffness
  double heading_damping = 0;  // N m s, and its damping
  OpenWater open_water;
  Thrust thrust;
  double rho_g = 0;    // N/m^3, water density times gravity
  double gravity = 0;  // m/s^2
  double level = 0;    // m, water level
  // Calm-water hydrostatics at the equilibrium (upright, level), for the README and tests:
  double equilibrium_draft = 0;  // m, where rho V = m
  double waterplane_area = 0;    // m^2
  double gm_transverse = 0;      // m, GM_T = KB + BM_T - KG
  double gm_longitudinal = 0;    // m
};

// Throws SceneError naming the key when the body cannot be made: a hull that does not float
// at any draft, a centre of gravity outside the hull, no stability in roll (GM_T <= 0), a
// propulsion given twice.
HullBody make_hull_body(const TriMesh& mesh, const Params& p);

// Where the body is and how it moves (trivially copyable: checkpoints store it whole).
struct HullBodyState {
  Vec3 position;                      // m, world position of G
  Mat3 rot;                           // ship frame to world
  Vec3 velocity;                      // m/s of G, world
  Vec3 omega;                         // rad/s, ship frame
  Vec3 force;                         // N, world, all forces of the last evaluation
  Vec3 moment;                        // N m, ship frame, about G
  double heading_ref = 0;             // rad, the heading the autopilot holds (it turns at
                                      // curvature times the speed over ground)
  double thrust = 0, open_water = 0;  // N, last evaluation
  double travel = 0;                  // m, G's distance over ground since t = 0
};

// The state at t = 0: the ship frame's origin at `origin`, upright, at `speed` along x.
HullBodyState initial_state(const HullBody& b, const Vec3& origin, double speed);

Vec3 origin_of(const HullBody& b, const HullBodyState& s);  // world position of the ship origin
Vec3 omega_world(const HullBodyState& s);

// Sets s.force and s.moment from the ice's force (world, N) and moment about the ship
// origin (world, N m) on the hull, and from everything else the header lists,
// at `time` (s, for a thrust schedule). `scratch` is the hydrostatics' workspace
// (ship/hydrostatics.h), kept by the caller.
void evaluate_forces(const HullBody& b, const TriMesh& mesh, const Vec3& ice_force,
                     const Vec3& ice_moment_origin, double time, HullBodyState& s,
                     std::vector<Vec3>& scratch);

void kick(const HullBody& b, HullBodyState& s, double h);    // velocities by h s of force
void drift(const HullBody& b, HullBodyState& s, double dt);  // pose by dt s of velocity

}  // namespace icedem
