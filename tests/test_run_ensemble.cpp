// `icedem run SCENE --seeds N` (issue 14 item 3): N realisations, each its own run in
// OUT/seed-K, and their mean steady resistance with a 95 % interval in OUT/ensemble.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/case_runner.h"
#include "run_helpers.h"
#include "scene/scene.h"

namespace icedem::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// What the seeds perturb: a random packing's realisation, from the scene's own seed; on a
// lattice, which has one, the starting gap in steps of d / N.
TEST(RunEnsemble, SeedsAreRandomPackingsOrOnALatticeStartingGapsOneNthOfASphereApart) {
  Params p = load_scene(source("tests/scenes/tiny-ship.toml"));
  std::string key;
  auto sets = cli::ensemble_sets(p, 3, &key);
  EXPECT_EQ(key, "ship.start_gap");
  ASSERT_EQ(sets.size(), 3u);
  EXPECT_EQ(sets[0], "ship.start_gap=" + exact(p.ship.start_gap));
  EXPECT_EQ(sets[2], "ship.start_gap=" + exact(p.ship.start_gap + 2 * p.ice.particle_diameter / 3));
  p.ice.packing = "random";
  p.ice.seed = 7;
  sets = cli::ensemble_sets(p, 2, &key);
  EXPECT_EQ(key, "ice.seed");
  EXPECT_EQ(sets, (std::vector<std::string>{"ice.seed=7", "ice.seed=8"}));
}

// Two realisations of the tiny ship (cover and duration long enough for a steady stage):
// ensemble.json's mean is the mean of the seeds' own summary.json means, its interval
// t_975(1) sd / sqrt(2) = 12.706 |a - b| / 2; the two differ (the perturbation changes the
// fracture), and each seed's folder records the set it ran with.
TEST(RunEnsemble, MeanAndIntervalComeFromTheSeedsOwnSummaries) {
  const fs::path d = temp_dir("run-ensemble");
  ASSERT_EQ(icedem("run " + source("tests/scenes/tiny-ship.toml") + tiny_ship_with_steady_stage() +
                       " --seeds 2 --jobs 2 "
                       "--threads 1 --out " +
                       (d / "e").string(),
                   (d / "log.txt").string()),
            0)
      << slurp(d / "log.txt");
  const json j = json::parse(slurp(d / "e" / "ensemble.json"));
  double m[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path seed = d / "e" / ("seed-" + std::to_string(k + 1));
    m[k] = json::parse(slurp(seed / "summary.json"))["mean_resistance"];
    EXPECT_NE(slurp(seed / "case.json").find(j["per_seed"][k]["set"].get<std::string>()),
              std::string::npos);
  }
  EXPECT_GT(std::abs(m[0] - m[1]), 1e-6 * m[0]);
  EXPECT_EQ(j["complete"], 2);
  EXPECT_EQ(j["perturbed_key"], "ship.start_gap");
  EXPECT_NEAR(j["mean_resistance"].get<double>(), (m[0] + m[1]) / 2, 1e-12 * m[0]);
  EXPECT_NEAR(j["ci95_resistance"].get<double>(), 12.706 * std::abs(m[0] - m[1]) / 2, 1e-9 * m[0]);
  EXPECT_NE(slurp(d / "log.txt").find("95 % interval"), std::string::npos);
  // The other figures come as intervals too: here the yaw moment, from the seeds' summaries.
  double y[2];
  for (int k = 0; k < 2; ++k)
    y[k] = json::parse(
        slurp(d / "e" / ("seed-" + std::to_string(k + 1)) / "summary.json"))["mean_yaw_moment"];
  EXPECT_NEAR(j["mean_yaw_moment"]["mean"].get<double>(), (y[0] + y[1]) / 2,
              1e-12 * (std::abs(y[0]) + std::abs(y[1])));
  EXPECT_NEAR(j["mean_yaw_moment"]["ci95"].get<double>(), 12.706 * std::abs(y[0] - y[1]) / 2,
              1e-9 * (std::abs(y[0]) + std::abs(y[1])));
  double regions = 0;
  for (const auto& [name, v] : j["resistance_by_region"].items())
    regions += v["mean"].get<double>();
  EXPECT_NEAR(regions, j["mean_resistance"].get<double>(),
              1e-9 * j["mean_resistance"].get<double>());
  fs::remove_all(d);
}

// Flags that do not fit an ensemble are refused with exit code 2, naming them.
TEST(RunEnsemble, BadSeedsAndFlagsThatCannotGoWithThemAreBadInput) {
  const fs::path d = temp_dir("run-ensemble-bad");
  const std::string scene = source("tests/scenes/tiny-ship.toml");
  const std::string log = (d / "log.txt").string();
  EXPECT_EQ(icedem("run " + scene + " --seeds 0 --out " + (d / "o").string(), log), 2);
  EXPECT_NE(slurp(log).find("--seeds must be >= 1"), std::string::npos) << slurp(log);
  EXPECT_EQ(icedem("run " + scene + " --jobs 2 --out " + (d / "o").string(), log), 2);
  EXPECT_NE(slurp(log).find("--jobs"), std::string::npos) << slurp(log);
  EXPECT_EQ(icedem("run " + scene + " --seeds 2 --until 0.1 --out " + (d / "o").string(), log), 2);
  EXPECT_NE(slurp(log).find("--until cannot go with --seeds"), std::string::npos) << slurp(log);
  fs::remove_all(d);
}

}  // namespace
}  // namespace icedem::test
