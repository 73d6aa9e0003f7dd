// The DEM simulation of level ice against a kinematic hull: builds the ice cover and the
// hull from Params, advances it by explicit time steps, and hands out read-only views.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "analysis/level_ice.h"
#include "analysis/pressure_area.h"
#include "core/params.h"
#include "core/state.h"
#include "geometry/hull_regions.h"
#include "sim/energy.h"
#include "sim/timers.h"
#include "view/state_view.h"

namespace icedem {

struct TriMesh;
struct HullBody;
struct HullBodyState;
struct WindowState;
class ByteWriter;
class ByteReader;

// Global ice load on the hull at one step.
struct HullLoad {
  Vec3 force_world;       // N, sum of ice forces on the hull, world frame
  Vec3 force_ship;        // N, ship frame: x forward, y port, z up
  double resistance = 0;  // N, force opposing the motion (positive resists)
  double yaw_moment = 0;  // N m about the vertical through the ship's origin (moment_world.z)
  Vec3 moment_world;      // N m, the ice's moment about the ship's origin, world frame
  // The resistance by component (issue 14 item 2), N; each sums to `resistance` up to
  // rounding. By the hull region holding the contact point (geometry/hull_regions.h)...
  double resistance_by_region[kHullRegions] = {};
  // ...and by the state of the sphere that pushes: joined to the level ice, or a broken
  // piece (analysis/level_ice.h).
  double resistance_by_state[analysis::kIceStates] = {};
};

// The ship's motion at one instant (forces.csv): for a kinematic hull its prescribed values.
struct ShipMotion {
  double speed = 0;  // m/s, surge: the centre of gravity's (the origin's when kinematic) velocity
                     // along the ship's x axis
  double heave = 0;  // m, rise of the ship's origin from where it started
  double roll = 0, pitch = 0, yaw = 0;  // rad (core/mat3.h attitude: pitch + bow down)
};

// Time step: the stated stable limit and what sets it.
struct StepLimit {
  double limit = 0;           // s, largest stable explicit step (see README)
  double bond_limit = 0;      // s, from the bonded lattice
  double contact_limit = 0;   // s, from free and wall contacts
  double damping_factor = 1;  // reduction sqrt(1+z^2)-z for the largest damping ratio
};

class Simulation {
 public:
  // `hull` may be null when params.ship.enabled is false. Throws std::runtime_error on a
  // scene that cannot be built (the message names the key).
  Simulation(const Params& params, const TriMesh* hull);
  // A scene of given particles and bonds instead of the level ice cover (tests, beams,
  // demonstrations). The ice.* keys are then unused; bond.* still set the bond model.
  Simulation(const Params& params, const TriMesh* hull, Particles particles, Bonds bonds);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void step();  // advance one time step dt()
  // A fixed particle (kFixed) moves at a prescribed velocity (m/s): the loaders of the
  // virtual laboratory. Ignored for a particle that is not fixed.
  void set_velocity(int particle, const Vec3& velocity);
  double time() const;  // s
  double dt() const;    // s
  long long steps() const;
  const StepLimit& step_limit() const;
  // c_ref of the drag's shielding by bonds (model/water_model.h); 0 when it is not in use.
  double drag_shield_reference() const;

  // Diagnostics after the last step.
  const HullLoad& hull_load() const;  // instantaneous load of the last step
  int bonds_total() const;
  int removed_at_start() const;  // spheres removed because the hull started inside them
  // The moving window's record (sim/ice_window.h); null without window.enabled.
  const WindowState* window_state() const;
  // Spheres per step over the run so far (the window's count changes; otherwise n).
  double mean_spheres() const;
  int bonds_broken() const;
  int bonds_intact() const;  // bonds in the cover not broken (O(bonds))
  int bonds_softening() const;
  // J spent crushing ice at the hull since the start (wall.crushing_strength; part of the
  // dissipated energy; 0 without crushing).
  double crushing_work() const;
  int boundary_released() const;  // boundary particles released where the hull reached them
  const std::vector<BreakEvent>& breaks() const;
  Energy energy() const;  // computed on demand (O(n))
  // Starts a new interval of the ledger's step residuals (Energy::step_residual); the run
  // calls it after each output row.
  void begin_ledger_interval();
  bool diverged(std::string* why) const;  // non-finite state or a particle above the speed limit
  // Sleeping ice (sim/sleep.h): whether this scene uses it, the spheres awake in the last
  // step, and the mean fraction awake over the steps so far (1 when it is not in use).
  bool sleeping_in_use() const;
  int spheres_awake() const;
  double mean_awake_fraction() const;

  // Per-triangle ice load, accumulated since reset_triangle_stats() (N, world frame).
  const TriMesh& hull_mesh() const;                           // ship frame; empty without a ship
  const std::vector<double>& triangle_area() const;           // m^2
  const std::vector<double>& triangle_pressure() const;       // Pa, last step
  const std::vector<double>& triangle_pressure_sum() const;   // Pa * steps since reset
  const std::vector<double>& triangle_pressure_peak() const;  // Pa since reset
  long long triangle_stat_steps() const;
  // Local pressure against patch area since reset_triangle_stats() (analysis/pressure_area.h):
  // patches of 0.5, 1, 2, 4 and 8 m cells on the hull, their peaks. Empty without a hull.
  const analysis::PressureArea& pressure_area() const;
  void reset_triangle_stats();

  // The ship as a body (ship.motion = "free"): what it is and where it is; null when the
  // hull is kinematic.
  bool free_hull() const;
  ShipMotion ship_motion() const;
  const HullBody* hull_body() const;
  const HullBodyState* hull_body_state() const;

  // Ship kinematics at time t. A free hull is where it is now, whatever t, and its
  // stem_travel(t) is the prescribed-speed estimate (the stage planner's first guess, which the
  // recorder replaces by the measured record); stem_travel_now() is what the ship made.
  Vec3 ship_position(double t) const;   // origin (keel, midships), world (m)
  double ship_heading(double t) const;  // rad
  double stem_travel(double t) const;   // m the waterline stem has moved past the ice edge
  double stem_travel_now() const;       // m, at time(): measured for a free hull

  // Geometry the stage detector needs.
  double bow_length() const;        // m, stem to full beam along the waterline
  double waterline_length() const;  // m, stem to stern along the waterline (0 without one)
  double ice_length() const;        // m; infinite with the moving window (its ice goes on)
  double waterline_stem_x() const;  // m, ship frame x of the stem at the water line

  // Checkpoints (sim/checkpoint.cpp): the whole dynamic state. load() expects a Simulation
  // built from the same scene; it throws CheckpointError otherwise.
  void save(ByteWriter& w) const;
  void load(ByteReader& r);

  StateView view();  // read-only view for the renderer
  const Particles& particles() const;
  const Bonds& bonds() const;
  const Params& params() const;
  const StepTimers& timers() const;
  double particle_diameter() const;  // m, actual (after fitting whole layers)
  int layers() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace icedem
