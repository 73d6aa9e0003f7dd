// Calibration (issue 13): the bond micro-parameters that make the scene's own packing, at its
// particle size, reproduce the ice's measured properties in the virtual laboratory
// (lab/lab_test.h):
//   ice.youngs_modulus      -> bond.modulus: E of the three-point bending test (the plate's
//                              bending modulus, which sets its characteristic length);
//   ice.flexural_strength   -> bond.strength: sigma_f of the same test;
//   ice.compressive_strength-> bond.shear_strength: sigma_c of the in-plane compression test.
// Without a compressive strength the shear strength keeps its ratio to the tensile one (the
// scene's bond.shear_strength / bond.strength, 1 by default). When the modulus is given it
// also sets the contact stiffness, contact.kn = wall.kn = E d (d the mean diameter), unless
// the scene sets them: the contact modulus equal to the bond's, as in Potyondy and Cundall's
// bonded-particle model, where contact and bond springs act in parallel.
//
// The search: the bending modulus is linear in bond.modulus at a fixed contact stiffness (the
// specimen is linear elastic below failure), so a secant step solves it; the strengths are
// proportional to the bond strengths at a fixed stiffness, so each is rescaled by target over
// measured. They are repeated until every target is met within 1 % (each test then checks
// within the 3 % the issue asks), the compressive strength within 3 %, at most 8 times. A
// prism's compressive strength is chaotic (a relative change of 1e-9 in the bond strengths
// moves it by up to 15 %), so on a lattice it is the mean over five such nudges. The lattices need
// one realisation; the random packing is measured as the mean over kRandomSeeds realisations
// (ice.seed and the next ones).
#pragma once
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/params.h"
#include "lab/lab_test.h"

namespace icedem {

struct CalibrationError : std::runtime_error {
  CalibrationError(const std::string& what, std::string key_name)
      : std::runtime_error(what), key(std::move(key_name)) {}
  std::string key;  // the target that cannot be reached
};

// One random beam, eight particles wide, scatters by 13 to 26 % (standard deviation over 12
// realisations, README: the lab study), so the mean over 12 has a standard error of 4 to 8 %.
constexpr int kRandomSeeds = 12;
// A lattice's compressive strength: the mean over this many nudges of 1e-9 in its bond strengths.
constexpr int kCompressionNudges = 5;

struct CalibrationTargets {
  double flexural_strength = 0;     // Pa; 0 = not a target
  double youngs_modulus = 0;        // Pa
  double compressive_strength = 0;  // Pa
  bool any() const {
    return flexural_strength > 0 || youngs_modulus > 0 || compressive_strength > 0;
  }
};
CalibrationTargets targets_of(const Params& scene);

// One round of the search: the micro-parameters tried and what the laboratory measured
// (means over the realisations).
struct CalibrationRound {
  double bond_modulus = 0, bond_strength = 0, bond_shear_strength = 0,
         contact_kn = 0;                                                       // Pa, Pa, Pa, N/m
  double flexural_strength = 0, youngs_modulus = 0, compressive_strength = 0;  // Pa, measured
  double flexural_strength_sd = 0, youngs_modulus_sd = 0,
         compressive_strength_sd = 0;  // Pa, over realisations
};

struct Calibration {
  CalibrationTargets targets;
  std::vector<CalibrationRound> rounds;  // the last is the result
  int realisations = 1;
  bool sets_contact_kn = false;  // contact.kn and wall.kn = E d
  double wall_seconds = 0;
  std::vector<LabResult> bending, compression;  // the last round's tests, one per realisation
  const CalibrationRound& result() const { return rounds.back(); }
};

// Throws CalibrationError naming the key of a target that cannot be reached, and why.
// `on_round`, when given, sees each round as it is measured (a progress report).
Calibration calibrate(const Params& scene, const CalibrationTargets& targets,
                      const std::function<void(const CalibrationRound&)>& on_round = {});

// Sets the derived keys (bond.modulus, bond.strength, bond.shear_strength, contact.kn and
// wall.kn as they apply) in `p` and lists them in p.derived.
void apply_calibration(Params& p, const Calibration& c);

// What determines a calibration, as canonical text: the packing, particle size, density,
// the bond and contact keys it does not derive, the targets and the protocol's version. Two
// scenes with the same text calibrate to the same micro-parameters.
std::string calibration_key(const Params& scene);

}  // namespace icedem
