// The three-point bending demonstration (issue 3): a floating ice beam pressed at mid-span by
// a descending cylinder (ship.heave_speed) breaks where beam theory puts the largest moment,
// under the load, and from the bottom, where bending puts the tension. The test runs the
// shipped scene, unchanged but for stopping at t = 1 s of its 2 s (528 spheres, under a second
// on one thread since issue 15 item 5 sized it for the window): a 30 m x 1.8 m beam of 0.9 m
// ice in two layers of 0.45 m spheres, longer than pi / beta = 25 m of Hetenyi's floating
// beam, the cylinder's axis at x = 15 m.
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
                       " --threads 1 --quiet --out " + run + " --set run.duration=1.0",
                   (d / "log").string()),
            0)
      << slurp(d / "log");
  const auto breaks = read_breaks(fs::path(run) / "breaks.csv");
  ASSERT_FALSE(breaks.empty()) << "the beam did not break by t = 1.0 s";
  // The first crack: every bond broken within 20 ms of the first lies under the cylinder's
  // axis (x = 15 m, within one sphere spacing of 0.45 m), and breaks in tension.
  const double spacing = 0.45;
  const double t0 = breaks.front().t;
  double z_first = INFINITY;
  for (const Break& b : breaks) {
    if (b.t > t0 + 0.02) break;
    EXPECT_NEAR(b.x, 15.0, spacing) << "t = " << b.t;
    EXPECT_EQ(b.mode, "tensile") << "t = " << b.t;
    if (b.t == t0) z_first = std::min(z_first, b.z);
  }
  // It starts in the bottom layer and reaches the top layer later. 900 kg/m^3 ice of 0.9 m
  // floats with its mid-plane at z = h / 2 - h rho_i / rho_w = 0.45 - 0.790 = -0.340 m, so the
  // bottom layer's centres sit at -0.565 m and the top layer's at -0.115 m; a bond's midpoint
  // belongs to a layer when it lies more than a quarter spacing beyond the mid-plane (the beam
  // bends a few cm under the load, far less than that).
  const double mid = 0.45 - 0.9 * 900.0 / 1025.0;
  EXPECT_LT(breaks.front().z, mid - spacing / 4);
  const auto top = std::find_if(breaks.begin(), breaks.end(),
                                [&](const Break& b) { return b.z > mid + spacing / 4; });
  ASSERT_NE(top, breaks.end()) << "the crack did not reach the top layer";
  EXPECT_GT(top->t, t0);
  EXPECT_LT(z_first, top->z);
  fs::remove_all(d);
}

}  // namespace icedem::test
