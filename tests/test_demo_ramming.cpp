// The ramming demonstration (issue 16 item 5, assets/scenes/demo-ramming.toml): the free
// 10 m hull under the scripted thrust "0:15e3, 5.5:-15e3, 8:30e3" rides up onto 0.6 m ice and
// is stopped by it, backs off it into open water, and rams it again, pitching up each time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "run_helpers.h"

namespace icedem::test {
namespace {

namespace fs = std::filesystem;

TEST(DemoRamming, ShipRidesUpIsStoppedBacksOffAndRamsAgain) {
  const fs::path d = temp_dir("demo-ramming");
  ASSERT_EQ(icedem("run " + source("assets/scenes/demo-ramming.toml") + " --threads 1 --out " +
                       (d / "run").string(),
                   (d / "log").string()),
            0)
      << slurp(d / "log");
  const Csv c = read_csv(d / "run" / "forces.csv");
  ASSERT_TRUE(c.finite) << c.first_bad;
  const size_t ct = c.col("t"), cv = c.col("ship_speed"), cp = c.col("pitch"),
               cs = c.col("stem_travel"), cb = c.col("bonds_broken");
  auto at = [&](double t) {  // the first row at or after t
    for (const auto& r : c.rows)
      if (r[ct] >= t) return r;
    return c.rows.back();
  };
  // Extremes over a window of time.
  auto over = [&](double t0, double t1, size_t col, bool largest) {
    double v = largest ? -INFINITY : INFINITY;
    for (const auto& r : c.rows)
      if (r[ct] >= t0 && r[ct] < t1) v = largest ? std::max(v, r[col]) : std::min(v, r[col]);
    return v;
  };
  const double deg = 3.14159265358979323846 / 180;
  // Ram 1 (15 kN ahead, 0 to 5.5 s): the bow rides up (pitch < 0 is bow up) by more than 5 deg,
  // and the ice stops the ship: 15 kN would drive the 16.4 t hull to several m/s in open water
  // (its R_ow is 0.1 kN at 1.5 m/s), and it is below 0.1 m/s when the astern order comes.
  EXPECT_LT(over(0, 5.5, cp, false), -5 * deg);
  EXPECT_LT(std::abs(at(5.45)[cv]), 0.1);
  const double first_reach = over(0, 5.5, cs, true);
  EXPECT_GT(first_reach, 1.0);  // the stem is well into the ice
  // Astern (5.5 to 8 s, and the way it carries after): it goes back out past the ice edge.
  EXPECT_LT(over(5.5, 8, cv, false), -1.0);
  EXPECT_LT(over(5.5, 10.5, cs, false), 0.0);
  // Ram 2 (30 kN from 8 s): in again past the first ram's reach, bow up again, breaking more.
  EXPECT_GT(over(10.5, 14.5, cs, true), first_reach);
  EXPECT_LT(over(10.5, 14.5, cp, false), -5 * deg);
  EXPECT_GT(c.rows.back()[cb], at(10.5)[cb]);
  fs::remove_all(d);
}

}  // namespace
}  // namespace icedem::test
