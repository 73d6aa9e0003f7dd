// Every parameter of a scene, in SI units. Defaults are the seed paper's Table 2 where
// it gives a value (Chen & Ji 2014); the rest are stated in the README's key table,
// which is generated from the registry in scene/keys.cpp.
#pragma once
#include <string>
#include <vector>

namespace icedem {

struct IceParams {
  double length = 150.0;           // m, along x (Table 2)
  double width = 50.0;             // m, along y (Table 2)
  double thickness = 0.6;          // m (Table 2)
  double particle_diameter = 0.3;  // m, requested; adjusted so whole layers fill the thickness
  double layers =
      0;  // whole layers through the thickness; 0 = round(thickness / particle_diameter)
  double density = 970.0;      // kg/m^3 (Table 2)
  double start_x = 0.0;        // m, x of the cover's near edge (the ship enters here)
  double spacing_ratio = 1.0;  // lattice spacing over diameter; < 1 starts the spheres overlapping
  double mass_ratio = 1.0;     // density of every other sphere (checkerboard) times this
  std::string packing = "cubic";  // cubic, hcp or random (geometry/packing.h)
  double radius_spread = 0.2;     // random packing: radii uniform in r_mean (1 +- this)
  double seed = 1;                // random packing: the realisation (a whole number)
  // The ice by its measured properties (issue 13); 0 = not given. When given, the run derives
  // the bond micro-parameters that reproduce them on the scene's packing (lab/calibration.h).
  double flexural_strength = 0;     // Pa, sigma_f of a three-point bending test
  double youngs_modulus = 0;        // Pa, E of the same test (the plate's bending modulus)
  double compressive_strength = 0;  // Pa, sigma_c of uniaxial compression in the plane
};

struct BondParams {
  bool enabled = true;            // join lattice neighbours by parallel bonds
  double strength = 1.2e6;        // Pa, sigma_b^max, tensile strength of eq. [1] (Table 2)
  double shear_strength = 1.2e6;  // Pa, tau limit of eq. [2]
  double modulus = 2.0e8;  // Pa, bond Young's modulus: k_n_bar = modulus / L0 (README: why 0.2 GPa)
  double shear_ratio = 0.5;   // k_s_bar / k_n_bar
  double radius_ratio = 1.0;  // lambda: bond radius = lambda * min(rA, rB)
  double softening = 1.0;     // k2 / k1: unloading slope over loading slope (Fig. 1b)
  double damping = 0.05;      // viscous damping ratio on bond normal and shear motion
};

struct ContactParams {
  bool enabled = true;
  double kn = 3.8e7;          // N/m, K_n (Table 2)
  double ks_ratio = 0.5;      // K_s / K_n (seed: K_s = 0.5 K_n)
  double friction = 0.3;      // mu_pp (Table 2)
  double restitution = 0.4;   // e_pp (Table 2)
  bool clamp_normal = false;  // clamp eq. [3] at zero (no attraction while separating)
};

struct WallParams {
  double kn = 3.8e7;         // N/m, normal stiffness of sphere-hull contact
  double friction = 0.1;     // mu_wp (Table 2)
  double restitution = 0.3;  // e_wp (Table 2)
  // Crushing of the ice at the hull (hull_contact.h): the contact's normal force is at most
  // this pressure times the area of the sphere cut by the hull's surface, and the overlap past
  // it crushes the sphere. 0 = the elastic contact of eq. [3] alone.
  double crushing_strength = 0;  // Pa
};

struct WaterParams {
  bool enabled = true;            // buoyancy and drag; gravity acts regardless
  double density = 1025.0;        // kg/m^3
  double level = 0.0;             // m, z of the free surface
  double drag_coefficient = 0.5;  // C_d of a sphere, on the submerged frontal area
  // The drag acts on the faces a sphere's bonded neighbours leave open (model/water_model.h):
  // a piece's drag is that of its surface, whatever the spheres it is made of. false: every
  // sphere has a lone sphere's drag.
  bool drag_shielding = true;
  double rotational_drag = 0.05;         // C_r: torque = -C_r rho_w r^5 |w| w (submerged fraction)
  double current_x = 0.0;                // m/s, current velocity
  double current_y = 0.0;                // m/s
  double kinematic_viscosity = 1.83e-6;  // m^2/s, sea water at 0 C (the free hull's R_ow)
};

struct BoundaryParams {
  bool enabled = true;           // resisting boundary on the far edge and both sides (Fig. 1a)
  double width = 0.0;            // m, band held by the boundary; 0 = one particle
  double stiffness_ratio = 1.0;  // tether stiffness over one bond's axial stiffness
  double damping_ratio = 1.0;    // tether damping over critical
  bool vertical = true;          // the tether also holds the band's height
};

// The moving domain (issue 14 item 1; sim/ice_window.h): the cover is a window that moves
// with a straight ship. Level ice is added ahead of the stem in strips of the scene's own
// packing, made periodic along x with the period ice.length, at its floating equilibrium; the
// far band moves with the front; spheres far enough astern are removed.
struct WindowParams {
  bool enabled = false;  // the cover moves with the ship
  double ahead = 60.0;   // m, level ice kept ahead of the waterline stem (front - stem)
  double astern = 15.0;  // m, spheres further behind the waterline stern than this are removed
  double strip = 5.0;    // m, length of cover added at once at the front
};

struct ShipParams {
  bool enabled = true;                            // a hull in the scene
  std::string hull = "../hulls/snow-dragon.obj";  // mesh path, relative to the scene file
  double draft = 9.0;        // m, keel depth below the water line (Table 1: H_wl)
  double speed = 1.0;        // m/s (Table 2)
  double turn_radius = 0.0;  // m, 0 = straight; > 0 turns to port, < 0 to starboard
  double start_gap = 1.0;    // m, open water between stem and ice edge at t = 0
  double y_offset = 0.0;     // m, lateral position of the track centre line
  double heave_speed = 0.0;  // m/s, vertical speed of the hull, + up (an indenter)
  // The ship as a body (issue 16, ship/free_hull.h): "kinematic" moves it on its prescribed
  // path at ship.speed; "free" integrates its six degrees of freedom under buoyancy, gravity,
  // thrust, water and ice. The keys below are read only when it is free; a mass or centre of
  // gravity left at 0 is derived (see the key table).
  std::string motion = "kinematic";
  double mass = 0;               // kg; 0 = the displacement at ship.draft
  double cg_ahead_of_cb = 0;     // m, centre of gravity ahead of the centre of buoyancy; 0 = level
  double cg_z = 0;               // m above the keel; 0 = at the water line its mass floats at
  double gyradius_roll = 0.35;   // k_xx over the waterline beam
  double gyradius_pitch = 0.25;  // k_yy over the waterline length
  double gyradius_yaw = 0.25;    // k_zz over the waterline length
  double heave_damping = 0.2;    // fraction of critical, linear, about the calm-water equilibrium
  double pitch_damping = 0.2;    // fraction of critical
  double roll_damping = 0.05;    // fraction of critical
  double thrust = 0;             // N, constant thrust; 0 = not this mode
  double power = 0;              // W delivered; thrust eta P / v capped at the bollard pull
  double propulsive_efficiency = 0.5;  // eta_D
  double bollard_pull = 0;             // N; 0 = from power and propeller_diameter
  std::string thrust_table;         // "v:T, v:T, ...": thrust (N) against speed (m/s), interpolated
  std::string thrust_schedule;      // "t:T, t:T, ...": thrust (N) from time t (s) to the next
  double propeller_diameter = 5.0;  // m, for the bollard-pull estimate
  double form_factor = 0.2;         // k of the open-water resistance (ship/propulsion.h)
  double heading_period = 30.0;     // s, natural period of the autopilot holding the heading
};

struct RunParams {
  double duration = 60.0;  // s of simulated time
  // m the ship travels over the run; > 0 sets duration = travel / ship.speed (a kinematic
  // hull), so the cases of a speed sweep cover the same track. 0 = not used.
  double travel = 0.0;
  double dt = 0.0;                // s; 0 = automatic (dt_safety * stable limit)
  double dt_safety = 0.8;         // fraction of the stated stable limit used by the automatic step
  double output_interval = 0.05;  // s between rows of forces.csv
  double checkpoint_interval =
      0.0;  // s of simulated time between checkpoints; 0 = none by simulated time
  double checkpoint_wall_interval =
      300.0;                   // s of wall clock between checkpoints; 0 = none by wall clock
  double gravity = 9.81;       // m/s^2
  double speed_limit = 100.0;  // m/s; a particle faster than this means divergence
  bool unprotected = false;    // allow run.dt above the limit and skip divergence checks
  // Sleeping ice (sim/sleep.h): spheres at rest far from the hull skip their force work.
  bool sleep = true;          // only in scenes with a ship, the disturbance it is judged by
  double sleep_speed = 1e-3;  // m/s: a sphere slower than this may sleep, one faster wakes it
};

struct Params {
  IceParams ice;
  BondParams bond;
  ContactParams contact;
  WallParams wall;
  WaterParams water;
  BoundaryParams boundary;
  WindowParams window;
  ShipParams ship;
  RunParams run;
  std::string scene_dir = ".";  // folder of the scene file, for relative paths
  // Keys the scene file or a --set gave (the rest kept their defaults), and keys whose values
  // the run derived from others (calibration); to_toml writes the derived ones as comments,
  // so a scene.toml read back derives them again rather than setting them.
  std::vector<std::string> given, derived;
  bool was_given(const std::string& key) const {
    for (const auto& k : given)
      if (k == key) return true;
    return false;
  }
};

}  // namespace icedem
