// Calibration (issue 13, lab/calibration.h): the bond micro-parameters that make a scene's
// packing reproduce the ice's measured properties, checked by measuring again; and the keys
// that ask for it (ice.flexural_strength, ice.youngs_modulus, ice.compressive_strength)
// through `icedem run`, `icedem lab` and `icedem calibrate`.
//
// Targets: sigma_f = 0.5 MPa and E = 2 GPa, the seed's ice (validation.md); 0.6 m ice in one
// layer of 0.6 m particles, the paper scenes' resolution. "Within 3 %" is the bound;
// the search stops at 1 %, and a fresh measurement of the same realisations repeats it to
// rounding. For the random packing the target is the mean over its kRandomSeeds realisations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "lab/calibration.h"
#include "lab/lab_test.h"
#include "lab/material.h"
#include "run_helpers.h"

namespace icedem::test {
namespace fs = std::filesystem;
namespace {

Params ice(const char* packing) {
  Params p;
  p.ice.packing = packing;
  p.ice.thickness = 0.6;
  p.ice.particle_diameter = 0.6;
  return p;
}

// The mean over the calibration's realisations of a fresh three-point bending test.
void remeasure(const Params& p, int realisations, double* sigma_f, double* E) {
  *sigma_f = *E = 0;
  for (int k = 0; k < realisations; ++k) {
    LabOptions o;
    o.seed_offset = k;
    const LabResult r = run_lab_test(p, o);
    *sigma_f += r.strength / realisations;
    *E += r.modulus / realisations;
  }
}

}  // namespace

// Under the sanitizers (short_runs()) the random packing, 12 realisations a round, is left out.
TEST(Calibration, ReproducesFlexuralStrengthAndModulusWithinThreePercentOnEveryPacking) {
  for (const char* packing : {"cubic", "hcp", "random"}) {
    if (short_runs() && std::string(packing) == "random") continue;
    Params p = ice(packing);
    const CalibrationTargets T{0.5e6, 2e9, 0};
    const Calibration c = calibrate(p, T);
    apply_calibration(p, c);
    double sf = 0, E = 0;
    remeasure(p, c.realisations, &sf, &E);
    std::printf(
        "[calibration] %s: %zu round(s), %d realisation(s), %.1f s: bond.modulus %.4g Pa, "
        "bond.strength %.4g Pa, "
        "contact.kn %.4g N/m -> sigma_f %.4g Pa, E %.4g Pa\n",
        packing, c.rounds.size(), c.realisations, c.wall_seconds, p.bond.modulus, p.bond.strength,
        p.contact.kn, sf, E);
    EXPECT_EQ(c.realisations, std::string(packing) == "random" ? kRandomSeeds : 1);
    EXPECT_NEAR(sf, T.flexural_strength, 0.03 * T.flexural_strength) << packing;
    EXPECT_NEAR(E, T.youngs_modulus, 0.03 * T.youngs_modulus) << packing;
    // The modulus sets the contacts: K_n = E d.
    EXPECT_DOUBLE_EQ(p.contact.kn, 2e9 * 0.6) << packing;
    EXPECT_DOUBLE_EQ(p.wall.kn, 2e9 * 0.6) << packing;
  }
}

// With the compressive strength a target as well, the shear strength is calibrated too, and
// the compressive strength measured again as the calibration measures it, the mean over
// kCompressionNudges nudges of 1e-9 in the bond strengths (one prism's is chaotic, up to 15 %
// from the next), within 3 %. On one cubic layer with tau_b = sigma_b the prism holds more than
// 2 MPa, so the shear strength comes out below the tensile one.
// Under the sanitizers (short_runs()) it is skipped: 40 prisms and beams, whose code the
// unreachable-target test below runs there.
TEST(Calibration, AddsTheCompressiveStrengthThroughTheShearStrength) {
  if (short_runs()) GTEST_SKIP() << "long: the normal build runs it (scripts/test.sh)";
  Params p = ice("cubic");
  const CalibrationTargets T{0.5e6, 2e9, 2e6};
  const Calibration c = calibrate(p, T);
  apply_calibration(p, c);
  LabOptions o;
  o.test = LabTest::kCompression;
  double sc = 0;
  for (int m = 0; m < kCompressionNudges; ++m) {
    Params nudged = p;
    nudged.bond.strength *= 1 + 1e-9 * m;
    nudged.bond.shear_strength *= 1 + 1e-9 * m;
    sc += run_lab_test(nudged, o).strength / kCompressionNudges;
  }
  std::printf(
      "[calibration] cubic with sigma_c: bond.strength %.4g Pa, bond.shear_strength %.4g Pa -> "
      "sigma_c %.4g Pa\n",
      p.bond.strength, p.bond.shear_strength, sc);
  EXPECT_NEAR(sc, T.compressive_strength, 0.03 * T.compressive_strength);
  EXPECT_NE(p.bond.strength, p.bond.shear_strength);
}

// A compressive strength the packing cannot reach: one cubic layer with sigma_f = 0.5 MPa
// asked for sigma_c = 20 MPa. Raising the bonds' shear strength does not raise it past what
// the prism carries before its bonds fail in tension (and it buckles out of its plane): the
// calibration sees the answer stall and refuses, naming the key and why.
TEST(Calibration, ACompressiveStrengthAboveWhatThePackingCarriesIsRefusedSayingWhy) {
  Params p = ice("cubic");
  try {
    calibrate(p, {0.5e6, 0, 20e6});
    FAIL() << "no error";
  } catch (const CalibrationError& e) {
    std::printf("[calibration] %s\n", e.what());
    EXPECT_EQ(e.key, "ice.compressive_strength");
    EXPECT_NE(std::string(e.what()).find("cannot be reached on this packing"), std::string::npos)
        << e.what();
  }
}

// The calibration depends on what determines it and on nothing else: the key text names the
// packing, particle size and targets, not the cover's size or the ship.
TEST(Calibration, TheCacheKeyHoldsWhatDeterminesACalibrationAndNothingElse) {
  Params a = ice("random"), b = a;
  a.ice.flexural_strength = b.ice.flexural_strength = 0.5e6;
  b.ice.length = 40;
  b.ship.speed = 3;
  EXPECT_EQ(calibration_key(a), calibration_key(b));
  b.ice.seed = 2;
  EXPECT_NE(calibration_key(a), calibration_key(b));
  b = a;
  b.ice.flexural_strength = 0.6e6;
  EXPECT_NE(calibration_key(a), calibration_key(b));
}

// Through the program: a scene that gives sigma_f and E runs with the derived bond keys,
// prints them, writes them in summary.json and (commented, as derived) in scene.toml, and a
// second run finds the calibration in the cache. A scene that gives a property and the bond key
// it determines is refused naming both; `icedem calibrate` writes a fragment that reproduces
// the targets in `icedem lab`.
TEST(Calibration, RunsCalibrateScenesThatGiveMeasuredPropertiesAndCacheIt) {
  const auto d = temp_dir("material");
  const fs::path cache = d / "cache";
  const std::string env = "ICEDEM_CACHE_DIR=" + cache.string() + " ";
  {
    std::ofstream(d / "s.toml")
        << "[ice]\nlength = 6.0\nwidth = 4.0\nthickness = 0.6\nparticle_diameter = 0.6\n"
           "packing = \"cubic\"\nflexural_strength = 0.5e6\nyoungs_modulus = 2e9\n"
           "[ship]\nenabled = false\n[run]\nduration = 0.2\noutput_interval = 0.02\n";
  }
  auto run = [&](const std::string& out, const fs::path& log) {
    const std::string cmd = env + ICEDEM_BINARY + " run " + (d / "s.toml").string() +
                            " --threads 1 --quiet --out " + (d / out).string() + " >" +
                            log.string() + " 2>&1";
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  ASSERT_EQ(run("a", d / "a.log"), 0) << slurp(d / "a.log");
  EXPECT_NE(slurp(d / "a.log").find("calibrated on the scene's cubic packing: bond.modulus ="),
            std::string::npos)
      << slurp(d / "a.log");
  const auto sum = nlohmann::json::parse(slurp(d / "a" / "summary.json"));
  EXPECT_FALSE(sum["material"]["cached"].get<bool>());
  EXPECT_NEAR(sum["material"]["measured"]["flexural_strength"].get<double>(), 0.5e6, 0.01 * 0.5e6);
  const double modulus = sum["material"]["derived"]["bond.modulus"].get<double>();
  const std::string scene = slurp(d / "a" / "scene.toml");
  EXPECT_NE(scene.find("# modulus = "), std::string::npos) << scene;
  EXPECT_NE(scene.find("derived by the run (calibration), not set"), std::string::npos);
  // Again: from the cache, the same bond modulus to the bit.
  ASSERT_EQ(run("b", d / "b.log"), 0) << slurp(d / "b.log");
  EXPECT_NE(slurp(d / "b.log").find("(cached)"), std::string::npos) << slurp(d / "b.log");
  const auto sum_b = nlohmann::json::parse(slurp(d / "b" / "summary.json"));
  EXPECT_TRUE(sum_b["material"]["cached"].get<bool>());
  EXPECT_EQ(sum_b["material"]["derived"]["bond.modulus"].get<double>(), modulus);
  // The scene as run reads back: its derived keys are comments, so it derives them again.
  EXPECT_EQ(icedem("run " + (d / "a" / "scene.toml").string() + " --threads 1 --quiet --out " +
                   (d / "c").string()),
            0);

  // A property and the key it determines: refused, both named.
  const fs::path log = d / "bad.log";
  EXPECT_EQ(icedem("run " + (d / "s.toml").string() + " --set bond.strength=1e6 --out " +
                       (d / "bad").string(),
                   log.string()),
            2);
  EXPECT_NE(slurp(log).find("'ice.flexural_strength' and 'bond.strength' are both set"),
            std::string::npos)
      << slurp(log);

  // icedem calibrate: its fragment's bond keys give the targets in the lab.
  const std::string cal =
      env + ICEDEM_BINARY + " calibrate " + (d / "s.toml").string() +
      " --target ice.flexural_strength=0.6e6 --target ice.youngs_modulus=3e9 --out " +
      (d / "cal").string() + " >" + (d / "cal.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cal.c_str()), 0) << slurp(d / "cal.log");
  const std::string fragment = slurp(d / "cal" / "calibration.toml");
  ASSERT_NE(fragment.find("[bond]\nmodulus = "), std::string::npos) << fragment;
  EXPECT_TRUE(fs::exists(d / "cal" / "calibration.md"));
  auto value = [&](const std::string& key) {
    const size_t at = fragment.find("\n" + key + " = ");
    return std::strtod(fragment.c_str() + at + key.size() + 4, nullptr);
  };
  const std::string sets =
      " --set ice.packing=cubic --set bond.modulus=" + exact(value("modulus")) +
      " --set bond.strength=" + exact(value("strength")) +
      " --set bond.shear_strength=" + exact(value("shear_strength")) +
      " --set contact.kn=" + exact(3e9 * 0.6);
  { std::ofstream(d / "plain.toml") << "[ice]\nthickness = 0.6\nparticle_diameter = 0.6\n"; }
  ASSERT_EQ(icedem("lab " + (d / "plain.toml").string() + " --test three-point-bending" + sets +
                       " --out " + (d / "lab").string(),
                   (d / "lab.log").string()),
            0)
      << slurp(d / "lab.log");
  const auto lab = nlohmann::json::parse(slurp(d / "lab" / "lab.json"));
  EXPECT_NEAR(lab["flexural_strength"].get<double>(), 0.6e6, 0.03 * 0.6e6);
  EXPECT_NEAR(lab["youngs_modulus"].get<double>(), 3e9, 0.03 * 3e9);
  EXPECT_TRUE(fs::exists(d / "lab" / "curve.csv"));
  fs::remove_all(d);
}

}  // namespace icedem::test
