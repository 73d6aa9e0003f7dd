// Stability suite (issue 5): one small scene per stress case in tests/stress/, each run with
// the AUTOMATIC time step. Every case must finish (exit 0, summary.json "complete": true, so
// no particle passed run.speed_limit), write only finite numbers to forces.csv and
// energy.csv, and keep the energy budget closed: the drift of energy.csv's balance_error
// (stored + dissipated - hull_work) from its first row stays below a per-case fraction of the
// energy put into the system.
//
// The energy put in, E_in, is the larger of the hull's work at the end (the only external
// source of energy in a hull case) and the largest potential energy released by gravity and
// buoyancy together (the source when the cover sinks, as with mass ratio 1000). The gravity
// and buoyancy terms themselves are large offsets (thousands of J that nearly cancel) and
// would make any bound a catch-all, so they never enter E_in alone. Each case also requires
// E_in above a floor, so the budget is tested on a run where something actually happened.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <vector>

#include "run_helpers.h"

namespace icedem::test {
namespace fs = std::filesystem;

namespace {

struct Case {
  const char* name;     // tests/stress/<name>.toml
  double tolerance;     // |balance drift| <= tolerance * E_in
  double min_input_j;   // E_in must exceed this (J): the case must do something
  const char* skip;     // non-null: a known engine bug, GTEST_SKIP with this reason
  bool impact = false;  // impact-dominated: the watch may report the integrator's own error
};

// Tolerances. The automatic step is 0.8 of the stated limit; velocity Verlet's energy error per
// contact event is second order in omega dt, so with omega dt <= 1 the budget closes to a few
// 1e-4 of E_in when the hull pushes a cover that bends and cracks quasi-statically (measured:
// 1e-4 to 8e-4). Those cases get 1 %, a margin of >10x that still catches a missed energy
// term (a lost dissipation or a bond force not booked is tens of % of E_in). Impact-dominated
// cases, where most of E_in passes through short, stiff collisions (10 m/s, a sliver triangle,
// a turning hull shouldering the ice, nearly plastic contacts), measured 0.1-0.7 %: 2 %.
// Rubble from the start (no bonds) has a small E_in (~70 J of hull work into loose spheres)
// and every sphere collides ballistically; measured 2.3 %: 5 %.
const Case kCases[] = {
    {"kn-x10", 0.01, 1000, nullptr},
    {"kn-x100", 0.01, 1000, nullptr},
    {"kn-x1000", 0.01, 500, nullptr},
    // Bonds 1000x stiffer: the breaking displacement is ~1e-6 m and a bond crosses its whole
    // softening branch within one or two steps; the release is booked from the last step's
    // elastic energy (trapezoid), so the budget still closes.
    {"bond-stiff", 0.01, 100, nullptr},
    {"small-particles", 0.01, 1, nullptr},
    {"mass-ratio-1000", 0.01, 1000, nullptr},
    {"speed-10", 0.02, 10000, nullptr, true},
    // 2 m of ice in five layers of 0.4 m spheres breaking at the stem (78 bonds): impact-like,
    // measured -1.02 % of E_in, so the breaking cases' 2 %.
    {"thick-2m", 0.02, 1000, nullptr},
    {"strength-0", 0.05, 10, nullptr},
    {"strength-x1000", 0.01, 1000, nullptr},
    {"restitution-1", 0.01, 1000, nullptr},
    {"restitution-0.01", 0.02, 1000, nullptr},
    {"friction-0", 0.01, 1000, nullptr},
    {"friction-1", 0.01, 1000, nullptr},
    {"ship-inside", 0.01, 1000, nullptr},
    {"sliver-triangle", 0.02, 1000, nullptr, true},
    {"turn-one-length", 0.02, 1000, nullptr},
    // Issue 17: ships that run to the end of their ice. The hull reaches the tethered band of
    // the resisting boundary, which then releases where the hull touches it, and the ship
    // leaves the cover. Before, the tethers pulled their spheres into the passing hull: the
    // first three of these diverged and the last two ended with the balance off by 12-20 % of
    // E_in. Measured now: 0.03 % (slow), 0.13-0.17 % (fast and long), 0.12 % (narrow), 0.30 %
    // (the turn into the side band); impact-dominated cases, so 2 %.
    {"run-out-fast", 0.02, 10000, nullptr},
    {"run-out-slow", 0.02, 1000, nullptr},
    {"run-out-long", 0.02, 10000, nullptr},
    // The turn shoulders the hull's side into the ice: impacts along the side. Since the drag
    // is shielded by bonds (stop 34), the broken pieces meet the hull freer, and the watch sees
    // one motion event at 1.4 s, 77.8 J against its 76 J threshold, with every force part's
    // books held: the integrator's error at the automatic step, as in the 10 m/s cases below.
    {"turn-into-side", 0.02, 10000, nullptr, true},
    {"narrow-cover", 0.02, 10000, nullptr},
};

// gtest prints a parameter with this; the default is a hex dump of the struct.
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

std::string test_name(const ::testing::TestParamInfo<Case>& info) {
  std::string s = info.param.name;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

}  // namespace

class StabilitySuite : public ::testing::TestWithParam<Case> {};

TEST_P(StabilitySuite, AutomaticStepFinishesFiniteWithBoundedEnergy) {
  const Case& c = GetParam();
  if (c.skip) {
    GTEST_SKIP() << c.skip;
  }
  const auto d = temp_dir(std::string("stability-") + c.name);
  const std::string scene = source(std::string("tests/stress/") + c.name + ".toml");
  const fs::path log = d / "log.txt";
  const int rc =
      icedem("run " + scene + " --threads 1 --quiet --out " + (d / "out").string(), log.string());
  ASSERT_EQ(rc, 0) << slurp(log);
  const auto sum = nlohmann::json::parse(slurp(d / "out" / "summary.json"));
  EXPECT_TRUE(sum["complete"].get<bool>()) << sum["status"];
  EXPECT_EQ(sum["status"].get<std::string>(), "complete");

  const Csv forces = read_csv(d / "out" / "forces.csv");
  const Csv energy = read_csv(d / "out" / "energy.csv");
  ASSERT_GT(forces.rows.size(), 5u);
  ASSERT_GT(energy.rows.size(), 5u);
  EXPECT_TRUE(forces.finite) << forces.first_bad;
  EXPECT_TRUE(energy.finite) << energy.first_bad;

  const size_t ig = energy.col("gravity"), ib = energy.col("buoyancy"),
               iw = energy.col("hull_work"), ie = energy.col("balance_error");
  const auto& first = energy.rows.front();
  const auto& last = energy.rows.back();
  double released = 0;
  for (const auto& r : energy.rows)
    released = std::max(released, (first[ig] + first[ib]) - (r[ig] + r[ib]));
  const double e_in = std::max(last[iw], released);
  const double drift = last[ie] - first[ie];
  RecordProperty("dt", std::to_string(sum["dt"].get<double>()));
  RecordProperty("steps", std::to_string(sum["steps"].get<long long>()));
  RecordProperty("bonds_broken", std::to_string(sum["bonds_broken"].get<int>()));
  RecordProperty("balance_drift_j", std::to_string(drift));
  RecordProperty("energy_in_j", std::to_string(e_in));
  std::printf(
      "[stability] %s: dt %.4g s, %lld steps, %.1f s wall, %d of %d bonds broken, drift %.4g J of "
      "E_in %.4g J (%.3g %%)\n",
      c.name, sum["dt"].get<double>(), sum["steps"].get<long long>(),
      sum["wall_seconds"].get<double>(), sum["bonds_broken"].get<int>(), sum["bonds"].get<int>(),
      drift, e_in, 100 * drift / e_in);
  EXPECT_GT(e_in, c.min_input_j) << "the case put too little energy in to test the budget";
  EXPECT_LE(std::abs(drift), c.tolerance * e_in)
      << "balance_error drifted " << drift << " J; E_in = " << e_in << " J (hull work " << last[iw]
      << " J, potential released " << released << " J)";
  // The run's own watch (issue 17) stays silent: none of these cases makes or loses energy in
  // a jump, so an event here is either a defect or a watch that cries wolf. The two cases
  // whose hull strikes the ice at 10 m/s (a straight ship, a sliver triangle) move the balance
  // by up to 1.5 times the threshold in the intervals of the first impacts, by the integrator's
  // own error at the automatic step (80-120 J of 0.05-0.2 MJ of work), and so does the turn
  // into the side band (78 J of 0.07 MJ): there an event is
  // allowed, but it must be the motion's (every part's books hold), not a force part's.
  for (const auto& ev : sum["energy_watch"]["events"]) {
    EXPECT_TRUE(c.impact) << "an energy event in a quasi-static case: " << ev.dump(2);
    EXPECT_EQ(ev["part"], "motion") << ev.dump(2);
  }
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(Stress, StabilitySuite, ::testing::ValuesIn(kCases), test_name);

// Spheres overlapping at the start (ice.spacing_ratio = 0.9): each bonded pair would push apart
// with K_n * 0.02 m = 7.6e5 N, twenty times what its bond carries (sigma_b A = 3.8e4 N), so every
// bond would break at once and the stored contact energy would blow the cover apart. The scene
// is refused up front, and the message names the largest overlap allowed.
TEST(StabilitySuiteRefusals, OverlappingStartBeyondWhatTheBondsCarryIsRefusedNamingTheLimit) {
  const auto d = temp_dir("stability-overlap");
  const fs::path log = d / "log.txt";
  EXPECT_EQ(icedem("run " + source("tests/stress/overlap-start.toml") + " --threads 1 --out " +
                       (d / "out").string(),
                   log.string()),
            2);
  const std::string msg = slurp(log);
  EXPECT_NE(msg.find("overlap by 0.02"), std::string::npos) << msg;
  EXPECT_NE(msg.find("the limit is an overlap of"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
  fs::remove_all(d);
}

}  // namespace icedem::test
