// The stated time step is real (issue 5): on the tiny ship scene, run.dt = 2x the stated limit
// with run.unprotected = true blows up within a few hundred steps, while run.dt = 1x the limit
// does not; and the protected run at 2x is refused up front (exit 2) with a message stating
// the limit. The limit is read from a first run's summary.json ("dt_limit").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "run_helpers.h"

namespace icedem::test {
namespace fs = std::filesystem;

namespace {

struct EnergyRun {
  bool finite = true;
  double ke_max = 0, ke_first = 0, drift = 0, hull_work = 0;
  int bonds = 0, broken = 0;
};

EnergyRun read_run(const fs::path& out) {
  const Csv e = read_csv(out / "energy.csv");
  const size_t kinetic = e.col("kinetic"), hull = e.col("hull_work"),
               balance = e.col("balance_error");
  EnergyRun r;
  r.finite = e.finite && !e.rows.empty();  // no rows: nothing to trust
  if (!e.rows.empty()) {
    r.ke_first = e.rows.front()[kinetic];
    for (const auto& v : e.rows) r.ke_max = std::max(r.ke_max, v[kinetic]);
    r.hull_work = e.rows.back()[hull];
    r.drift = e.rows.back()[balance] - e.rows.front()[balance];
  }
  const auto sum = nlohmann::json::parse(slurp(out / "summary.json"));
  r.bonds = sum["bonds"].get<int>();
  r.broken = sum["bonds_broken"].get<int>();
  return r;
}

double stated_limit(const fs::path& d, const std::string& scene) {
  const fs::path out = d / "probe";
  if (icedem("run " + scene +
             " --threads 1 --quiet --set run.duration=0.02 --set run.output_interval=0.02 --out " +
             out.string()) != 0)
    return NAN;
  return nlohmann::json::parse(slurp(out / "summary.json"))["dt_limit"].get<double>();
}

}  // namespace

TEST(StabilityTimeStep, TwiceTheLimitBlowsUpUnprotectedAndIsRefusedProtected) {
  const auto d = temp_dir("stability-dt");
  const std::string scene = source("tests/scenes/tiny-ship.toml");
  const double limit = stated_limit(d, scene);
  ASSERT_TRUE(std::isfinite(limit) && limit > 0);

  // 2x unprotected over the same 0.3 s as 1x (~1700 steps): the hull loads the ice from
  // ~0.04 s, and the stiffest mode (a compressed pair's bond and contact in parallel against
  // the wall) grows without bound.
  const fs::path x2 = d / "x2";
  const int rc2 = icedem(
      "run " + scene + " --threads 1 --quiet --set run.dt=" + exact(2 * limit) +
          " --set run.unprotected=true --set run.duration=0.3 --set run.output_interval=0.005"
          " --out " +
          x2.string(),
      (d / "x2.log").string());
  // 1x over the same window, and on to 0.3 s with the hull in the ice (first touch ~0.04 s).
  const fs::path x1 = d / "x1";
  ASSERT_EQ(
      icedem("run " + scene + " --threads 1 --quiet --set run.dt=" + exact(limit) +
                 " --set run.duration=0.3 --set run.output_interval=0.005 --out " + x1.string(),
             (d / "x1.log").string()),
      0)
      << slurp(d / "x1.log");
  const EnergyRun r1 = read_run(x1);
  EXPECT_TRUE(r1.finite);
  EXPECT_LT(r1.broken, r1.bonds / 10) << "1x the limit broke most bonds";
  EXPECT_GT(r1.hull_work, 1000.0) << "the hull must be in the ice at 1x";
  EXPECT_LT(r1.ke_max, 10 * r1.hull_work) << "kinetic energy far above the work put in at 1x";

  // The unprotected 2x run may finish (exit 0) or stop with a non-finite state; a crash is a bug.
  ASSERT_TRUE(rc2 == 0 || rc2 == 3) << "exit " << rc2 << ": " << slurp(d / "x2.log");
  const EnergyRun r2 = read_run(x2);
  std::printf(
      "[dt] limit %.6g s; 1x: KE max %.4g J, hull work %.4g J, drift %.4g J, %d of %d broken; "
      "2x unprotected: exit %d, KE first %.4g J, KE max %.4g J, finite %d, %d of %d broken\n",
      limit, r1.ke_max, r1.hull_work, r1.drift, r1.broken, r1.bonds, rc2, r2.ke_first, r2.ke_max,
      static_cast<int>(r2.finite), r2.broken, r2.bonds);
  // Blown up: non-finite, kinetic energy orders above the stable run's, every bond broken, or
  // more energy created than the hull put in (an unstable mode storing energy in the springs).
  const bool blew_up = !r2.finite || r2.ke_max > 1e6 * std::max(r1.ke_max, 1.0) ||
                       r2.broken == r2.bonds || std::abs(r2.drift) > r2.hull_work;
  EXPECT_TRUE(blew_up) << "2x the stated limit did not blow up: the limit is not the real one";
  // (Bond breakage alone is no criterion: the unstable mode may store its energy in contacts.)

  // Protected 2x: refused before anything is written, naming the limit as the engine prints it.
  const fs::path xp = d / "x2p";
  EXPECT_EQ(icedem("run " + scene + " --set run.dt=" + exact(2 * limit) + " --out " + xp.string(),
                   (d / "x2p.log").string()),
            2);
  const std::string msg = slurp(d / "x2p.log");
  EXPECT_NE(msg.find("above the stable limit " + std::to_string(limit) + " s"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("run.dt"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(xp / "summary.json"));
  fs::remove_all(d);
}

// At run.dt = 1x the stated limit the run must not only stay finite but keep its energy budget
// under hull load. (It used not to: the limit took min(bond, contact) although touching lattice
// neighbours have bond and contact springs in parallel; at 1x the budget drifted +127 % of the
// hull's work. The limit now adds them.) 5 %: at the stability edge velocity Verlet's energy
// error is of order (omega dt)^2 / 8 = 0.5 of the highest mode's energy, which holds a small
// share of the total; a wrong limit gives tens of percent.
TEST(StabilityTimeStep, BudgetClosesAtTheStatedLimit) {
  const auto d = temp_dir("stability-dt-budget");
  const std::string scene = source("tests/scenes/tiny-ship.toml");
  const double limit = stated_limit(d, scene);
  ASSERT_EQ(icedem("run " + scene + " --threads 1 --quiet --set run.dt=" + exact(limit) +
                   " --set run.duration=0.3 --out " + (d / "x1").string()),
            0);
  const EnergyRun r1 = read_run(d / "x1");
  EXPECT_LE(std::abs(r1.drift), 0.05 * r1.hull_work);
  fs::remove_all(d);
}

}  // namespace icedem::test
