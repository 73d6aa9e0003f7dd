#include "lab/calibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>

#include "geometry/ice_cover.h"
#include "geometry/packing.h"

namespace icedem {
namespace {

constexpr int kMaxRounds = 8;
constexpr double kTolerance = 0.01;  // each target within 1 % (the tests check 3 %)...
constexpr double kCompressionTolerance =
    0.03;  // ...but the compressive strength, a noisy mean, 3 %
// The protocol's version: bump it when the laboratory or the search changes what a
// calibration gives, so that cached calibrations of an older protocol are not reused.
constexpr int kProtocol = 2;  // 2: random specimens cut from inside a larger plate

bool is_random(const Params& p) {
  PackingType t;
  return parse_packing(p.ice.packing, &t) && t == PackingType::kRandom;
}

struct Stats {
  double mean = 0, sd = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x / static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

std::string pa(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

CalibrationTargets targets_of(const Params& p) {
  return {p.ice.flexural_strength, p.ice.youngs_modulus, p.ice.compressive_strength};
}

Calibration calibrate(const Params& scene, const CalibrationTargets& T,
                      const std::function<void(const CalibrationRound&)>& on_round) {
  const auto wall0 = std::chrono::steady_clock::now();
  Calibration cal;
  cal.targets = T;
  cal.realisations = is_random(scene) ? kRandomSeeds : 1;
  const double d = count_packing(packing_spec(scene.ice)).diameter;  // the mean sphere diameter (m)
  Params p = scene;
  cal.sets_contact_kn = T.youngs_modulus > 0 && !scene.was_given("contact.kn");
  if (cal.sets_contact_kn) p.contact.kn = T.youngs_modulus * d;
  const double lam = p.bond.radius_ratio;
  // First guesses from the cubic lattice's closed forms (README: the model): E = E_b pi
  // lambda^2 / 4, and a one-layer sheet's sigma_f about 0.6 of the bond strength.
  if (T.youngs_modulus > 0) p.bond.modulus = T.youngs_modulus * 4 / (kPi * lam * lam);
  const double shear_ratio = p.bond.strength > 0 ? p.bond.shear_strength / p.bond.strength : 1.0;
  if (T.flexural_strength > 0) {
    p.bond.strength = T.flexural_strength / 0.6;
    if (T.compressive_strength <= 0) p.bond.shear_strength = shear_ratio * p.bond.strength;
  }
  if (T.compressive_strength > 0) p.bond.shear_strength = T.compressive_strength / 3;

  auto measure = [&](const Params& q) {
    CalibrationRound r;
    r.bond_modulus = q.bond.modulus, r.bond_strength = q.bond.strength,
    r.bond_shear_strength = q.bond.shear_strength;
    r.contact_kn = q.contact.kn;
    // The tests of one round: three-point bending of every realisation and, with a compressive
    // target, compression. A prism's compressive strength is chaotic (which bond breaks next: a
    // relative change of 1e-9 in the bond strengths moves it by up to 15 %), so a lattice's is
    // the mean over kCompressionNudges such nudges; a random packing's realisations already
    // differ. The tests are independent and small (a few hundred spheres, where one step is too
    // little work to share between threads): they run side by side, each on one thread (the
    // step's own parallel loops are nested inside this one, so inactive), in a fixed order of
    // results, so the calibration does not depend on the number of threads.
    struct Job {
      Params q;
      LabOptions o;
    };
    std::vector<Job> jobs;
    const int nudges =
        T.compressive_strength > 0 ? (cal.realisations > 1 ? 1 : kCompressionNudges) : 0;
    for (int k = 0; k < cal.realisations; ++k) {
      LabOptions o;
      o.seed_offset = k;
      o.test = LabTest::kThreePointBending;
      jobs.push_back({q, o});
      o.test = LabTest::kCompression;
      for (int m = 0; m < nudges; ++m) {
        Params nudged = q;
        nudged.bond.strength *= 1 + 1e-9 * m;
        nudged.bond.shear_strength *= 1 + 1e-9 * m;
        jobs.push_back({nudged, o});
      }
    }
    std::vector<LabResult> results(jobs.size());
    std::vector<std::exception_ptr> errors(jobs.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (long j = 0; j < static_cast<long>(jobs.size()); ++j) {
      try {
        results[j] = run_lab_test(jobs[j].q, jobs[j].o);
      } catch (...) {
        errors[j] = std::current_exception();
      }
    }
    for (const auto& err : errors)
      if (err) std::rethrow_exception(err);
    std::vector<double> sf, e, sc;
    cal.bending.clear(), cal.compression.clear();
    for (const LabResult& res : results) {
      if (res.test == LabTest::kThreePointBending) {
        cal.bending.push_back(res);
        sf.push_back(res.strength);
        e.push_back(res.modulus);
      } else {
        cal.compression.push_back(res);
        sc.push_back(res.strength);
      }
    }
    const Stats a = stats(sf), b = stats(e);
    r.flexural_strength = a.mean, r.flexural_strength_sd = a.sd;
    r.youngs_modulus = b.mean, r.youngs_modulus_sd = b.sd;
    if (!sc.empty()) {
      const Stats c = stats(sc);
      r.compressive_strength = c.mean, r.compressive_strength_sd = c.sd;
    }
    return r;
  };
  auto off = [](double measured, double target) {
    return target > 0 ? std::abs(measured / target - 1) : 0.0;
  };

  for (int round = 0; round < kMaxRounds; ++round) {
    const CalibrationRound r = measure(p);
    cal.rounds.push_back(r);
    if (on_round) on_round(r);
    if (!(r.flexural_strength > 0) || !std::isfinite(r.youngs_modulus))
      throw CalibrationError(
          "the three-point bending specimen did not break within thirty times its expected failure "
          "time "
          "(bond.strength " +
              pa(p.bond.strength) + " Pa, bond.modulus " + pa(p.bond.modulus) + " Pa)",
          T.flexural_strength > 0 ? "ice.flexural_strength" : "ice.youngs_modulus");
    const double worst = std::max(
        {off(r.flexural_strength, T.flexural_strength), off(r.youngs_modulus, T.youngs_modulus),
         off(r.compressive_strength, T.compressive_strength) * kTolerance / kCompressionTolerance});
    if (worst <= kTolerance) break;
    if (round + 1 == kMaxRounds) {
      std::string key = "ice.flexural_strength";
      if (off(r.youngs_modulus, T.youngs_modulus) >= worst) key = "ice.youngs_modulus";
      if (off(r.compressive_strength, T.compressive_strength) >= worst)
        key = "ice.compressive_strength";
      throw CalibrationError(key + ": not met after " + std::to_string(kMaxRounds) +
                                 " rounds (sigma_f " + pa(r.flexural_strength) + " Pa, E " +
                                 pa(r.youngs_modulus) + " Pa, sigma_c " +
                                 pa(r.compressive_strength) + " Pa against the targets)",
                             key);
    }
    // The bending modulus: a secant step on bond.modulus once two rounds differ, proportional
    // before.
    if (T.youngs_modulus > 0) {
      double next = p.bond.modulus * T.youngs_modulus / r.youngs_modulus;
      if (cal.rounds.size() >= 2) {
        const CalibrationRound& a = cal.rounds[cal.rounds.size() - 2];
        const double slope =
            (r.youngs_modulus - a.youngs_modulus) / (r.bond_modulus - a.bond_modulus);
        if (std::isfinite(slope) && slope > 0)
          next = r.bond_modulus + (T.youngs_modulus - r.youngs_modulus) / slope;
      }
      if (!(next > 0))
        throw CalibrationError("ice.youngs_modulus = " + pa(T.youngs_modulus) +
                                   " Pa cannot be reached on this packing: its "
                                   "contacts alone (contact.kn = " +
                                   pa(p.contact.kn) + " N/m) make the bending specimen stiffer (" +
                                   pa(r.youngs_modulus) + " Pa at bond.modulus " +
                                   pa(r.bond_modulus) + " Pa)",
                               "ice.youngs_modulus");
      p.bond.modulus = next;
    }
    if (T.flexural_strength > 0) {
      const double f = T.flexural_strength / r.flexural_strength;
      p.bond.strength *= f;
      if (T.compressive_strength <= 0) p.bond.shear_strength = shear_ratio * p.bond.strength;
    }
    if (T.compressive_strength > 0) {
      // The compressive strength must answer the shear strength; a specimen that fails in
      // tension whatever the shear strength cannot reach a higher target.
      // Against the latest round whose shear strength was at most half of this one's.
      for (size_t k = cal.rounds.size() - 1; k-- > 0;) {
        const CalibrationRound& a = cal.rounds[k];
        const double raised = r.bond_shear_strength / a.bond_shear_strength;
        if (raised < 2) continue;
        const double answered = r.compressive_strength / a.compressive_strength;
        if (answered < 1 + 0.2 * (raised - 1) && r.compressive_strength < T.compressive_strength)
          throw CalibrationError(
              "ice.compressive_strength = " + pa(T.compressive_strength) +
                  " Pa cannot be reached on this packing: raising bond.shear_strength " +
                  pa(raised) + "-fold moved the compressive strength only from " +
                  pa(a.compressive_strength) + " to " + pa(r.compressive_strength) +
                  " Pa; the specimen fails by its bonds' tension, which ice.flexural_strength "
                  "fixes",
              "ice.compressive_strength");
        break;
      }
      p.bond.shear_strength *= T.compressive_strength / r.compressive_strength;
    }
  }
  cal.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return cal;
}

void apply_calibration(Params& p, const Calibration& c) {
  const CalibrationRound& r = c.result();
  auto derive = [&](const char* key) {
    if (std::find(p.derived.begin(), p.derived.end(), key) == p.derived.end())
      p.derived.push_back(key);
  };
  if (c.targets.youngs_modulus > 0) p.bond.modulus = r.bond_modulus, derive("bond.modulus");
  if (c.targets.flexural_strength > 0) p.bond.strength = r.bond_strength, derive("bond.strength");
  if (c.targets.flexural_strength > 0 || c.targets.compressive_strength > 0)
    p.bond.shear_strength = r.bond_shear_strength, derive("bond.shear_strength");
  if (c.sets_contact_kn) {
    p.contact.kn = r.contact_kn, derive("contact.kn");
    if (!p.was_given("wall.kn")) p.wall.kn = r.contact_kn, derive("wall.kn");
  }
}

std::string calibration_key(const Params& s) {
  const CalibrationTargets T = targets_of(s);
  std::string k;
  char buf[96];
  auto add = [&](const char* name, double v) {
    std::snprintf(buf, sizeof buf, "%s=%.17g\n", name, v);
    k += buf;
  };
  std::snprintf(buf, sizeof buf, "protocol=%d\nice.packing=%s\n", kProtocol, s.ice.packing.c_str());
  k += buf;
  add("ice.thickness", s.ice.thickness);
  add("ice.particle_diameter", s.ice.particle_diameter);
  add("ice.layers", s.ice.layers);
  add("ice.spacing_ratio", s.ice.spacing_ratio);
  add("ice.radius_spread", s.ice.radius_spread);
  add("ice.seed", s.ice.seed);
  add("ice.density", s.ice.density);
  add("ice.flexural_strength", T.flexural_strength);
  add("ice.youngs_modulus", T.youngs_modulus);
  add("ice.compressive_strength", T.compressive_strength);
  add("bond.shear_ratio", s.bond.shear_ratio);
  add("bond.radius_ratio", s.bond.radius_ratio);
  add("bond.softening", s.bond.softening);
  add("bond.damping", s.bond.damping);
  if (T.youngs_modulus <= 0) add("bond.modulus", s.bond.modulus);
  if (T.flexural_strength <= 0) add("bond.strength", s.bond.strength);
  if (T.flexural_strength <= 0 || T.compressive_strength <= 0)
    add("bond.shear_strength", s.bond.shear_strength);
  if (T.youngs_modulus <= 0 || s.was_given("contact.kn")) add("contact.kn", s.contact.kn);
  add("contact.ks_ratio", s.contact.ks_ratio);
  add("contact.friction", s.contact.friction);
  add("contact.restitution", s.contact.restitution);
  add("contact.clamp_normal", s.contact.clamp_normal ? 1 : 0);
  return k;
}

}  // namespace icedem
