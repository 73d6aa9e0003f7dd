// The bond loop runs its arithmetic on kBondLanes bonds at a time (issue 15 item 1) and keeps
// the softening law, the energy sums and the adds into the particles scalar and in bond
// order. Each lane does what one bond did alone, so the width of the chunks must not change
// a single bit: one bond at a time (lanes = 1, the scalar loop's order), three at a time
// (chunks that end mid-vector, with padded lanes) and the full width must agree exactly, on
// a lattice (one bond type, whose constants fill the lanes once) and on a random packing
// (a type per bond, gathered), through softening and breaking.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/params.h"
#include "core/state.h"
#include "geometry/ice_cover.h"
#include "model/bond_model.h"

using namespace icedem;

namespace {

struct BondRun {
  Particles P;
  Bonds B;
  std::vector<BondStepResult> results;
};

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// A cover pulled apart and sheared: every sphere moves with a velocity that grows with its
// distance from the centre, and spins, so that the bonds stretch, bend and twist past their
// strength within the steps (the positions advance by v dt; no other force acts, so the test
// sees the bond kernel alone).
BondRun run_bonds(const std::string& packing, int lanes, int steps) {
  Params p;
  p.ice.length = 4, p.ice.width = 3, p.ice.thickness = 0.5, p.ice.particle_diameter = 0.25;
  p.ice.packing = packing;
  if (packing == "random") p.ice.particle_diameter = 0.5;  // one layer of d = h
  BondRun r;
  build_ice_cover(p, r.P, r.B);
  block_bonds(r.B, r.P.size());
  bond_types(r.P, r.B, p.bond);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = r.P.size();
  for (int i = 0; i < n; ++i) {
    const Vec3 x = r.P.pos[i] - Vec3{2, 1.5, 0};
    r.P.vel[i] = Vec3{0.4 * x.x, 0.2 * x.y + 0.1 * x.x, 0.05 * u(rng)};
    r.P.omega[i] = Vec3{u(rng), u(rng), u(rng)} * 0.5;
  }
  const double dt = 1e-4;
  for (int s = 0; s < steps; ++s) {
    for (int i = 0; i < n; ++i) r.P.force[i] = {}, r.P.torque[i] = {};
    r.results.push_back(bond_forces(r.P, r.B, p.bond, dt, s * dt, lanes));
    for (int i = 0; i < n; ++i) r.P.pos[i] += r.P.vel[i] * dt;
  }
  return r;
}

void expect_identical(const BondRun& a, const BondRun& b, const std::string& what) {
  ASSERT_EQ(a.results.size(), b.results.size());
  for (size_t s = 0; s < a.results.size(); ++s) {
    EXPECT_EQ(std::memcmp(&a.results[s].dissipated, &b.results[s].dissipated, sizeof(double)), 0)
        << what << ", step " << s;
    EXPECT_EQ(std::memcmp(&a.results[s].work, &b.results[s].work, sizeof(double)), 0)
        << what << ", step " << s;
    EXPECT_EQ(std::memcmp(&a.results[s].stored, &b.results[s].stored, sizeof(double)), 0)
        << what << ", step " << s;
    EXPECT_EQ(a.results[s].broke, b.results[s].broke) << what << ", step " << s;
  }
  EXPECT_TRUE(same_bits(a.P.force, b.P.force)) << what;
  EXPECT_TRUE(same_bits(a.P.torque, b.P.torque)) << what;
  EXPECT_TRUE(same_bits(a.B.fs, b.B.fs)) << what;
  EXPECT_TRUE(same_bits(a.B.mn, b.B.mn)) << what;
  EXPECT_TRUE(same_bits(a.B.ms, b.B.ms)) << what;
  EXPECT_TRUE(same_bits(a.B.kappa, b.B.kappa)) << what;
  EXPECT_TRUE(same_bits(a.B.energy0, b.B.energy0)) << what;
  EXPECT_TRUE(same_bits(a.B.damage, b.B.damage)) << what;
  EXPECT_TRUE(same_bits(a.B.ratio, b.B.ratio)) << what;
  EXPECT_TRUE(same_bits(a.B.state, b.B.state)) << what;
  EXPECT_TRUE(same_bits(a.B.break_time, b.B.break_time)) << what;
  EXPECT_TRUE(same_bits(a.B.break_mode, b.B.break_mode)) << what;
}

}  // namespace

TEST(BondLanes, AnyChunkWidthGivesBitIdenticalForcesStatesAndSumsThroughBreaking) {
  for (const std::string packing : {"cubic", "random"}) {
    const int steps = 400;
    const BondRun one = run_bonds(packing, 1, steps);
    // The test means something only if the bonds soften and break on the way, with the
    // chunks' membership changing as they do.
    int broken = 0, softening = 0;
    for (uint8_t s : one.B.state) broken += s == kBroken, softening += s == kSoftening;
    EXPECT_GT(broken, 0) << packing;
    EXPECT_GT(softening + broken, one.B.size() / 20) << packing;
    EXPECT_LT(broken, one.B.size()) << packing << ": some bonds must stay, or nothing is summed";
    if (packing == "random") {
      EXPECT_GT(one.B.types.size(), 1u) << "a type per bond";
    } else {
      EXPECT_EQ(one.B.types.size(), 1u);
    }
    expect_identical(one, run_bonds(packing, 3, steps), packing + ", 3 lanes against 1");
    expect_identical(one, run_bonds(packing, kBondLanes, steps),
                     packing + ", " + std::to_string(kBondLanes) + " lanes against 1");
  }
}
