// Energy budget on the README's default scene (issue 5): on assets/scenes/quick.toml the
// balance closes within 1 %:
//   |balance_error(t_end) - balance_error(t_0)| <= 0.01 * E_in,
//   E_in = max(hull_work(t_end), largest potential released by gravity + buoyancy).
// The hull is the only external source of energy in this scene, so its work is what the
// budget must account for; the gravity and buoyancy terms are large offsets (their sum is
// ~ +300 J at t = 0 while each is thousands of J) and the cover floats at equilibrium, so the
// released potential stays far below the hull's work; it is in E_in only so that the bound
// cannot be made small by a cover sinking. Normalising by |gravity| or |buoyancy| alone would
// allow a drift of the size of the whole hull work and be a catch-all.
//
// The first test runs the whole scene, 4 s, as the README's default run does (about a minute
// on one core): issue 17 found the balance breaking in jumps after 2.7 s, where the crack has
// split the cover and the bow's keel edge meets loose pieces, which a run stopped at 2 s never
// saw. The bound holds at every row, not only the last, and the run's own energy watch stays
// silent. Under the sanitizers (short_runs()) it runs 0.8 s: the full length is the normal
// build's, and scripts/test.sh runs it on every CI pass. The two-step check runs
// run.dt = 0.3 and 0.6 of the stated limit with run.duration = 1 (0.8 s in the ice), the two
// runs in parallel on one thread each. Under the sanitizers (short_runs()) they run 0.8 s and
// 0.5 s: the hull has then done ~28 kJ and ~15 kJ of work, still far above the floors below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "run_helpers.h"

namespace icedem::test {
namespace fs = std::filesystem;

namespace {

struct Budget {
  bool finite = true;
  double drift = 0, e_in = 0, hull_work = 0;
  double worst = 0;  // largest |balance_error(t) - balance_error(t_0)| over the rows (J)
  size_t rows = 0;
};

Budget budget(const fs::path& out) {
  const Csv e = read_csv(out / "energy.csv");
  const size_t gravity = e.col("gravity"), buoyancy = e.col("buoyancy"), hull = e.col("hull_work"),
               balance = e.col("balance_error");
  Budget b;
  b.finite = e.finite;
  b.rows = e.rows.size();
  if (e.rows.empty()) {  // no budget at all: fail every bound
    b.finite = false;
    b.drift = b.e_in = NAN;
    return b;
  }
  const double bal0 = e.rows.front()[balance],
               pot0 = e.rows.front()[gravity] + e.rows.front()[buoyancy];
  double released = 0;
  for (const auto& v : e.rows) released = std::max(released, pot0 - (v[gravity] + v[buoyancy]));
  for (const auto& v : e.rows) b.worst = std::max(b.worst, std::abs(v[balance] - bal0));
  b.hull_work = e.rows.back()[hull];
  b.drift = e.rows.back()[balance] - bal0;
  b.e_in = std::max(b.hull_work, released);
  return b;
}

// Runs the quick scene to its end (0.8 s under the sanitizers) with `extra` keys at the
// automatic step and checks that its books close within 1 % of the energy put in, at every row.
// Returns the run's summary and the hull's work (J).
std::pair<nlohmann::json, double> expect_quick_scene_closes(const std::string& name,
                                                            const std::string& extra) {
  const auto d = temp_dir(name);
  const std::string scene = source("assets/scenes/quick.toml");
  const std::string duration = short_runs() ? "0.8" : "4";  // 4 s: the scene's own run.duration
  EXPECT_EQ(icedem("run " + scene + " --threads 1 --quiet --set run.duration=" + duration + extra +
                       " --out " + (d / "auto").string(),
                   (d / "auto.log").string()),
            0)
      << slurp(d / "auto.log");
  const Budget b = budget(d / "auto");
  const auto sum = nlohmann::json::parse(slurp(d / "auto" / "summary.json"));
  std::printf(
      "[energy] quick.toml%s to %s s: dt %.4g s, %lld steps, %d bonds broken, drift %.4g J of "
      "E_in %.4g J (%.3g %%)\n",
      extra.c_str(), duration.c_str(), sum["dt"].get<double>(), sum["steps"].get<long long>(),
      sum["bonds_broken"].get<int>(), b.drift, b.e_in, 100 * b.drift / b.e_in);
  EXPECT_TRUE(b.finite);
  EXPECT_GT(b.hull_work, 1000.0) << "the hull must have worked on the ice";
  EXPECT_GT(sum["bonds_broken"].get<int>(), 0) << "the scene must break ice";
  EXPECT_LE(std::abs(b.drift), 0.01 * b.e_in);
  EXPECT_LE(b.worst, 0.01 * b.e_in) << "the balance left the bound before the end";
  EXPECT_TRUE(sum["energy_watch"]["events"].empty()) << sum["energy_watch"].dump(2);
  fs::remove_all(d);
  return {sum, b.hull_work};
}

}  // namespace

TEST(EnergyBudget, QuickSceneClosesWithinOnePercentToItsEndAtTheAutomaticStep) {
  expect_quick_scene_closes("energy-quick", "");
}

// The same with the ice crushing at the hull (wall.crushing_strength = 2 MPa): the crushing work
// sigma_c A d(delta_c) is booked as dissipated and the elastic part's spring as stored, so the
// books close as well as without it. The crushing must be a real share of the hull's work
// (measured 6.2 kJ of 73.5 kJ), or the test would not see it: at least 2 %.
TEST(EnergyBudget, QuickSceneWithCrushingAtTheHullClosesWithinOnePercentToItsEnd) {
  const auto [sum, hull_work] =
      expect_quick_scene_closes("energy-quick-crush", " --set wall.crushing_strength=2e6");
  ASSERT_TRUE(sum["hull_crushing_work_j"].is_number());
  EXPECT_GT(sum["hull_crushing_work_j"].get<double>(), 0.02 * hull_work);
}

TEST(EnergyBudget, QuickSceneClosesAtTwoExplicitSteps) {
  const auto d = temp_dir("energy-quick-dt");
  const std::string scene = source("assets/scenes/quick.toml");
  ASSERT_EQ(
      icedem("run " + scene +
             " --threads 1 --quiet --set run.duration=0.02 --set run.output_interval=0.02 --out " +
             (d / "probe").string()),
      0);
  const double limit =
      nlohmann::json::parse(slurp(d / "probe" / "summary.json"))["dt_limit"].get<double>();
  const double f[2] = {0.3, 0.6};
  int rc[2] = {-1, -1};
  std::vector<std::thread> runs;
  for (int k = 0; k < 2; ++k)
    runs.emplace_back([&, k] {
      rc[k] = icedem("run " + scene + " --threads 1 --quiet --set run.duration=" +
                         (short_runs() ? "0.5" : "1") + " --set run.dt=" + exact(f[k] * limit) +
                         " --out " + (d / ("dt" + std::to_string(k))).string(),
                     (d / ("dt" + std::to_string(k) + ".log")).string());
    });
  for (auto& t : runs) t.join();
  Budget b[2];
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(rc[k], 0) << slurp(d / ("dt" + std::to_string(k) + ".log"));
    b[k] = budget(d / ("dt" + std::to_string(k)));
    std::printf(
        "[energy] quick.toml to %s s at dt = %.1f x limit: drift %.4g J of E_in %.4g J (%.3g %%)\n",
        short_runs() ? "0.5" : "1", f[k], b[k].drift, b[k].e_in, 100 * b[k].drift / b[k].e_in);
    EXPECT_TRUE(b[k].finite);
    EXPECT_GT(b[k].hull_work, 500.0);
    EXPECT_LE(std::abs(b[k].drift), 0.01 * b[k].e_in) << "at dt = " << f[k] << " x limit";
  }
  // The error shrinks with the step, or both are within 1 % (the trajectories differ with dt,
  // so a tiny error may not shrink exactly: then both being inside the bound is what counts).
  const double rel0 = std::abs(b[0].drift) / b[0].e_in, rel1 = std::abs(b[1].drift) / b[1].e_in;
  EXPECT_TRUE(rel0 <= rel1 || (rel0 <= 0.01 && rel1 <= 0.01)) << rel0 << " vs " << rel1;
  fs::remove_all(d);
}

}  // namespace icedem::test
