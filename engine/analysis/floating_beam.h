// A floating beam of the continuum, pressed down at one edge: the reference that the
// laboratory's floating-edge test is held against when its loader meets the ice at a speed
// (issue 13: does a bonded sheet that grinds at a bow's speed do what elastic ice would do?).
//
// The beam is Timoshenko's (shear and rotary inertia kept: at a bow's speed the first crack
// forms within a few thicknesses of the load, where Euler-Bernoulli's beam is too stiff), of
// width b, thickness h, length L, free at both ends, on Hetenyi's Winkler foundation
// rho_w g b per metre (the water's buoyancy, bounded where the section floods or lifts out
// when `flooding` is set; no added mass, no drag: the DEM's water has none for vertical motion
// beyond its drag). Per metre of length:
//   rho A w_tt = (kappa G A (w_x - psi))_x - rho_w g b w + p        (w down, m)
//   rho I psi_tt = (E I psi_x)_x + kappa G A (w_x - psi)              (psi the section's turn)
// A = b h, I = b h^3 / 12, G = E / (2 (1 + nu)), kappa = 5/6.
//
// Discretised on a staggered grid (w at nodes x_i = i dx, psi at the cells' centres, so that
// shear and bending do not lock), as the energy
//   U = sum_cells [kappa G A gamma^2 + E I (psi' )^2] dx / 2 + sum_nodes rho_w g b w^2 dx_i / 2
// with lumped masses, stepped by velocity Verlet at dt = 0.8 / omega_max, omega_max bounding
// the grid's highest frequency (dt about 0.33 dx / sqrt(E / rho)). Its energy books close
// within 0.5 % (the tests check it): the elastic part to the step's second order, the
// crushing's dissipation to its first (the cap is booked at the step's end).
//
// The loader presses one node, `load_position_m` from the edge x = 0 (the DEM's roller sits
// on the first particles in: about d / 2). It moves down at `speed_m_s` (reached over
// `ramp_time_s` from rest, linearly; 0 = a step, an impact). It pushes and never pulls:
// - elastic (crushing_strength_pa = 0): the loader pushes the node through a stiff spring,
//   `contact_stiffness_n_per_m` (the lab passes the DEM's loader contact: contact.kn per
//   particle across). At a bow's speed the spring takes much of the loader's travel over the
//   first milliseconds, so where the beam first fails then depends on it (stiffer: nearer
//   the load), as a DEM's edge does on its contact stiffness;
// - crushing: the contact carries at most sigma_c a delta, delta the loader's overlap past
//   the beam's top at the node and a (m^2 per m of overlap) the contact area's growth with it.
//   A row of equal spheres of diameter d across b, each cut by a plane to depth delta, has
//   area (b / d) pi (d delta - delta^2) ~ pi b delta: a = pi b. Below the cap the contact is
//   a stiff spring (`contact_stiffness_n_per_m`); the overlap beyond the cap is crushed away,
//   as the engine's hull contact does (model/hull_contact.h).
//
// The beam fails where the outer fibre's stress 6 |M| / (b h^2) first reaches sigma_f, M =
// E I psi_x at a node: the result is that time, that node's distance from the load, and the
// loader's force then and as a measured load (its window means). SI units throughout.
#pragma once
#include <vector>

namespace icedem::analysis {

struct FloatingBeamInput {
  double length_m = 60;      // L (m)
  double width_m = 6.4;      // b (m)
  double thickness_m = 0.8;  // h (m)
  double youngs_modulus_pa = 2e9;
  double poisson = 0.3;                     // sets G = E / (2 (1 + nu)) (-)
  double shear_coefficient = 5.0 / 6.0;     // kappa, a rectangular section's (-)
  double ice_density = 970;                 // rho_i (kg/m^3)
  double water_density = 1025;              // rho_w (kg/m^3)
  double gravity = 9.81;                    // g (m/s^2)
  double flexural_strength_pa = 0.5e6;      // sigma_f (Pa)
  double load_position_m = 0.4;             // the loaded node's distance from the edge x = 0 (m)
  double speed_m_s = 1;                     // the loader's speed down, once ramped (m/s)
  double ramp_time_s = 0;                   // from rest to speed_m_s, linearly (s); 0 = an impact
  double crushing_strength_pa = 0;          // sigma_c (Pa); 0 = a rigid loader
  double crushing_area_per_depth_m = 0;     // a: contact area per metre of overlap (m^2/m)
  double contact_stiffness_n_per_m = 1e10;  // the contact's spring below the crushing cap
  // The water's bounds: true = a section's buoyancy stops growing once its top is under water
  // (deflection past the freeboard h (1 - rho_i / rho_w)) and stops falling once its bottom is
  // out (lifted past the draft h rho_i / rho_w), as a sheet of floating cells does; false =
  // Hetenyi's linear foundation at any deflection.
  bool flooding = false;
  double dx_m = 0.05;      // the grid's spacing (m)
  double end_time_s = 10;  // stop here if the beam has not failed by then (s)
  // The loader's force is also averaged over windows of this length on a fixed grid, [k W,
  // (k + 1) W) (s; 0 = none), as a measured load is a mean over its sampling time (the lab's
  // curve's), and a stiff contact's force rings.
  double average_window_s = 0;
};

struct FloatingBeamResult {
  bool broke = false;
  double break_time_s = 0;      // when 6 |M| / (b h^2) first reached sigma_f (s)
  double break_distance_m = 0;  // that node's distance from the load (m)
  double force_at_break_n = 0;  // the loader's force then (N)
  // The largest of its means over whole windows before the break; for a break within the
  // first window, the mean from the start to the break (N).
  double peak_mean_force_n = 0;
  double loader_displacement_m = 0;  // the loader's travel at the break (m)
  double loader_impulse_ns = 0;      // the time integral of the loader's force (N s)
  double crushed_depth_m = 0;        // the overlap crushed away by then (m)
  double dt_s = 0;
  long long steps = 0;
  // Energy books at the end (J): the loader's work, and the beam's kinetic and elastic energy
  // and the crushing's dissipation; work = kinetic + elastic + crushing to the step's order.
  double loader_work_j = 0, kinetic_j = 0, elastic_j = 0, crushing_j = 0;
  // One per closed window: its end (s), the loader's mean force over it (N), the loaded
  // node's deflection then (m). peak_mean_force_n is the largest of these forces, or the
  // cut-short first window's.
  struct Sample {
    double t, force, deflection;
  };
  std::vector<Sample> samples;
};

// Hetenyi's semi-infinite floating beam under an edge load (validation.md, "Beams"), for the
// beam above: beta = (3 rho_w g / (E h^3))^(1/4) (1/m), the first crack at pi / (4 beta) (m),
// at the load sigma_f b h^2 beta / 1.934 (N).
double hetenyi_beta_per_m(double youngs_modulus_pa, double thickness_m, double water_density,
                          double gravity);
double hetenyi_beta_per_m(const FloatingBeamInput& in);
double hetenyi_failure_load_n(const FloatingBeamInput& in);
double hetenyi_crack_distance_m(const FloatingBeamInput& in);

// Runs the beam until it fails or end_time_s. Throws std::invalid_argument naming the first
// input that is not positive and finite where it must be (or a load outside the beam).
FloatingBeamResult drive_floating_beam(const FloatingBeamInput& in);

}  // namespace icedem::analysis
