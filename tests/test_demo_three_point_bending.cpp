// The three-point bending demonstration (issue 3): a floating ice beam pressed at mid-span by
// a descending cylinder (ship.heave_speed) breaks where beam theory puts the largest moment,
// under the load, and from the bottom, where bending puts the tension. The beam is shortened
// from the shipped 16 m x 0.6 m to 12 m x 0.3 m (still longer than pi / beta = 10.9 m of
// Hetenyi's floating beam) so the test runs in seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "run_helpers.h"

namespace icedem::test {
namespace fs = std::filesystem;

namespace {
struct Break {
  double t, x, y, z;
  std::string mode;
};

std::vector<Break> read_breaks(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string line;
  std::getline(in, line);  // header: t,x,y,z,bond,mode
  std::vector<Break> out;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    Break b;
    std::string cell;
    std::getline(f, cell, ','), b.t = std::stod(cell);
    std::getline(f, cell, ','), b.x = std::stod(cell);
    std::getline(f, cell, ','), b.y = std::stod(cell);
    std::getline(f, cell, ','), b.z = std::stod(cell);
    std::getline(f, cell, ',');
    std::getline(f, b.mode, ',');
    out.push_back(b);
  }
  return out;
}
}  // namespace

TEST(DemoThreePointBending, FloatingBeamCracksUnderTheLoadFromTheBottomUp) {
  const auto d = temp_dir("tpb");
  const std::string run = (d / "run").string();
  ASSERT_EQ(icedem("run " + source("assets/scenes/demo-three-point-bending.toml") +
                       " --threads 1 --quiet --out " + run +
                       " --set ice.length=12 --set ice.width=0.3 --set ship.start_gap=-6.15 --set "
                       "run.duration=0.7",
                   (d / "log").string()),
            0)
      << slurp(d / "log");
  const auto breaks = read_breaks(fs::path(run) / "breaks.csv");
  ASSERT_FALSE(breaks.empty()) << "the beam did not break by t = 0.7 s";
  // The first crack: every bond broken within 20 ms of the first lies under the cylinder's
  // axis (x = 6 m, within one sphere spacing of 0.1 m), and breaks in tension.
  const double t0 = breaks.front().t;
  double z_first = INFINITY;
  for (const Break& b : breaks) {
    if (b.t > t0 + 0.02) break;
    EXPECT_NEAR(b.x, 6.0, 0.1) << "t = " << b.t;
    EXPECT_EQ(b.mode, "tensile") << "t = " << b.t;
    if (b.t == t0) z_first = std::min(z_first, b.z);
  }
  // It starts in the bottom layer (centres at z = -0.25 m below the water line for 900 kg/m^3
  // ice of 0.3 m in three layers) and reaches the top layer later.
  EXPECT_LT(breaks.front().z, -0.2);
  const auto top =
      std::find_if(breaks.begin(), breaks.end(), [](const Break& b) { return b.z > -0.1; });
  ASSERT_NE(top, breaks.end()) << "the crack did not reach the top layer";
  EXPECT_GT(top->t, t0);
  EXPECT_LT(z_first, top->z);
  fs::remove_all(d);
}

}  // namespace icedem::test
