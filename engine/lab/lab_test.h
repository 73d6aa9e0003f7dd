// The virtual ice laboratory (issue 13): a specimen cut from the scene's own packing, at its
// particle size, loaded as the standard tests load ice, and its strength and modulus measured
// the way those tests report them.
//
// Widths are b = max(2 h, 8 d), d the (mean) particle diameter: at least eight particles across
// (a beam of one random layer two particles wide scatters by 50 % between realisations; eight
// wide, by 11 %).
//   three-point bending (laboratory, dry, no gravity): a beam of thickness h (the ice's),
//     width b, on two rollers a span L = 12 h apart, with h overhanging each; a roller
//     presses mid-span down. Span over depth 12 keeps the shear deflection of a beam with
//     E / G near 2.6 to about 2 % (Timoshenko). sigma_f = 3 P L / (2 b h^2) (6 P a a' / (L b h^2)
//     when the roller, seated on a particle, is at a and a' from the supports); E from the slope
//     of P against the beam's own deflection: P L^3 / (48 E I) at mid-span, I = b h^3/12.
//   cantilever (in situ, floating, gravity and water on): a beam of width b and free length
//     8 h from a clamped root (2 h of the cover held fixed); a roller presses down h / 2 from
//     the free end, L = 7.5 h from the root. sigma_f = 6 P L / (b h^2); E from P L^3 / (3 E I)
//     against the load point's deflection relative to the root. The water under the beam adds
//     a foundation, so this E reads high by the buoyancy's share (small while L << l_c).
//   compression (laboratory, dry): a prism of thickness h, width b and length 2.5 b (the
//     length over width recommended for ice compression specimens by the IAHR working group,
//     Schwarz et al. 1981, Cold Reg. Sci. Technol. 4:245), loaded in its plane along its length
//     between two platens closing at a constant rate. sigma_c = P / (b h); E from the slope of
//     stress against the strain of the middle 60 % of the length (an extensometer, free of
//     the platens' seat).
//   floating edge (in situ, floating; issue 14 item 5's closed form): a beam of width b and
//     length 1.5 pi / beta (Hetenyi's beta = (3 rho_w g / (E h^3))^(1/4), E the scene's
//     ice.youngs_modulus or the lattice's estimate), free at both ends; a roller presses down
//     on the first particles in from one end, across the width (or over `loader_width`, a patch
//     load), quasi-statically or, given `speed`, at that speed from the first step (an impact,
//     as a bow meets the edge). Hetenyi's semi-infinite beam: w(0) = 2 P beta / (rho_w g b), so
//     the edge's stiffness gives beta and E; the largest moment 0.3224 P / beta at pi / (4 beta)
//     gives sigma_f = 1.934 P_f / (b h^2 beta); the crack is where the bonds broke by failure.
//     The foundation is linear only while the loaded edge is above water (the stiffness is
//     fitted below the freeboard); past it the edge floods and the crack moves out.
// The beams' deflection is fitted over all their free particles to beam theory's shape plus a
// rigid motion (lab_test.cpp says how), so a particle pressed in under a roller weighs little.
// The rollers and platens are rows of overlapping fixed spheres of diameter h, each seated on
// the specimen where it meets it (one random layer's surface is uneven), moved at a prescribed
// speed. Loading rate: the loaders move so that the elastic estimate of failure comes after
// 10 periods of the specimen's lowest mode (LabOptions::periods), ramped up over the first two
// periods: quasi-static, as the rate test shows (LabTest.*). Field beams fail in about a
// second; these in 0.1 to 2 s. The load is its mean over each 1 % of that time; the peak
// before it first falls below half of it is the failure load.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/params.h"
#include "core/vec3.h"

namespace icedem {

class Simulation;

enum class LabTest { kThreePointBending, kCantilever, kCompression, kFloatingEdge };
bool parse_lab_test(const std::string& name, LabTest* test);
const char* lab_test_name(LabTest test);

struct LabOptions {
  LabTest test = LabTest::kThreePointBending;
  double angle_deg = 0;          // the specimen's axis against the cover's x axis (anisotropy)
  double length = 0, width = 0;  // m, overrides of the standard specimen (0 = standard)
  int seed_offset = 0;           // random packing: realisation ice.seed + seed_offset
  double speed = 0;  // m/s, the loader's speed from the first step (an impact); 0 = quasi-static
  double loader_width = 0;  // m, floating edge: the loader's width, centred (0 = the beam's)
  double periods =
      10;  // the elastic estimate of failure comes after this many periods of the lowest mode
};

struct LabResult {
  LabTest test;
  // The specimen (m): its length along the load path, width and thickness; the span or
  // lever arm L of the strength formula.
  double length = 0, width = 0, thickness = 0, lever = 0;
  double rate = 0;  // m/s, the loaders' speed
  int particles = 0, bonds = 0, bonds_broken = 0;
  double dt = 0, wall_seconds = 0;
  long long steps = 0;
  double peak_force = 0;  // N
  double strength = 0;    // Pa: flexural (bending tests) or compressive
  double modulus = 0;     // Pa, from the elastic slope
  // Floating edge (NAN until measured): the edge's stiffness dP/dw(0) (N/m) and Hetenyi's
  // beta from it (1/m); beta from the deflection's shape near the load (1/m); the median
  // distance from the load of the bonds broken up to failure, and of the first (m).
  double edge_stiffness = NAN, beta = NAN, beta_shape = NAN;
  double crack_distance = NAN, first_break_distance = NAN;
  // Floating edge: the distance from the load of the first bond to pass its strength (the
  // onset of softening, eq. [1]-[2]; m), when it does so, and its time (s): the counterpart
  // of the continuum's first failure below, which is the onset too. A softening bond breaks
  // later, once the softening law's whole branch is crossed.
  double first_damage_distance = NAN, first_damage_time = NAN;
  // Floating edge loaded across the whole width (a line load), on a scene that gives
  // ice.youngs_modulus and ice.flexural_strength: the continuum's Timoshenko beam
  // (analysis/floating_beam.h) of the same size, material, loader position and loading, pressed
  // through the DEM's loader contact, elastic as the DEM's is (`continuum`), and the same beam
  // under a loader that crushes as the hull's contact does at the scene's wall.crushing_strength
  // (capped at sigma_c pi b delta: a row of spheres across b; `continuum_crushing`), where the
  // scene sets it. Each: the distance from the load where its outer fibre first reaches sigma_f
  // (m), the loader's force as the DEM's is measured (the largest of its means over the
  // samples' windows before then, on the DEM's grid of windows; from the start for a break
  // within the first) (N), and that time (s). NAN otherwise: a patch load is two-dimensional,
  // which this beam is not.
  struct BeamFailure {
    double distance = NAN, load = NAN, time = NAN;  // m, N, s
  };
  BeamFailure continuum, continuum_crushing;
  // The elastic-contact beam's loader force, the mean over each sample's window as `force`
  // is, at each sample of `t` (N; NAN after it broke, or without the beam).
  std::vector<double> continuum_force;
  // The load-displacement curve, one sample per 1 % of the estimated failure time.
  std::vector<double> t, displacement, deflection, force;  // s, m (loader), m (specimen's own), N
};

// Why `options` cannot be run on `scene`, or "" when they can: a loader width for a test other
// than the floating edge, a speed or width that is not finite and >= 0, a floating edge
// without water, gravity, or ice lighter than the water.
std::string lab_refusal(const Params& scene, const LabOptions& options);

// Runs one test on the scene's packing and bond parameters. `at_end`, when given, sees the
// simulation at the end (the picture of the failed specimen). Throws std::invalid_argument
// naming the problem: a specimen smaller than its particles, a packing it cannot be cut from.
LabResult run_lab_test(const Params& scene, const LabOptions& options,
                       const std::function<void(Simulation&)>& at_end = {});

}  // namespace icedem
