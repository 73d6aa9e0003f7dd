// Determinism (issue 5): the same scene with 1 and 2 threads, and twice with the same
// thread count, writes bit-identical forces.csv and breaks.csv. Every parallel loop writes
// only its own items and forces are gathered per particle in a fixed order.
#include <gtest/gtest.h>

#include <algorithm>

#include "run_helpers.h"

namespace icedem::test {
namespace fs = std::filesystem;

TEST(RunDeterminism, OneAndTwoThreadsAndARepeatGiveIdenticalResults) {
  const auto d = temp_dir("determinism");
  // 0.8 s of tiny-ship, 0.4 s under the sanitizers (short_runs()).
  const std::string scene =
      source("tests/scenes/tiny-ship.toml") + (short_runs() ? " --set run.duration=0.4" : "");
  ASSERT_EQ(icedem("run " + scene + " --threads 1 --out " + (d / "t1").string()), 0);
  ASSERT_EQ(icedem("run " + scene + " --threads 2 --out " + (d / "t2").string()), 0);
  ASSERT_EQ(icedem("run " + scene + " --threads 2 --out " + (d / "t2b").string()), 0);
  const std::string f1 = slurp(d / "t1" / "forces.csv");
  ASSERT_GT(f1.size(), 1000u);
  EXPECT_EQ(f1, slurp(d / "t2" / "forces.csv"));
  EXPECT_EQ(f1, slurp(d / "t2b" / "forces.csv"));
  EXPECT_EQ(slurp(d / "t1" / "breaks.csv"), slurp(d / "t2" / "breaks.csv"));
  // The scene must actually break ice, or the comparison proves little.
  const std::string breaks = slurp(d / "t1" / "breaks.csv");
  EXPECT_GT(std::count(breaks.begin(), breaks.end(), '\n'), 1);
  fs::remove_all(d);
}

}  // namespace icedem::test
