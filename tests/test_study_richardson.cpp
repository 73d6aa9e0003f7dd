// `icedem study`: Richardson extrapolation and the observed order on synthetic numbers, the
// honest refusals (non-monotone, not converging), and the command on three tiny cases.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/case_runner.h"
#include "cli/plots.h"
#include "run_helpers.h"

namespace icedem::cli {
namespace {

namespace fs = std::filesystem;

double f2(double h) {
  return 3.25 + 40.0 * h * h;
}  // f0 + C h^2

TEST(StudyRichardson, SecondOrderDataGivesPTwoAndTheLimit) {
  const Richardson r = richardson(0.1, 0.2, 0.4, f2(0.1), f2(0.2), f2(0.4));
  ASSERT_TRUE(r.ok) << r.note;
  EXPECT_NEAR(r.p, 2.0, 1e-9);
  EXPECT_NEAR(r.extrapolated, 3.25, 1e-9 * 3.25);
  EXPECT_TRUE(r.note.empty()) << r.note;
}

TEST(StudyRichardson, UnevenRatiosAreSolvedForP) {
  const Richardson r = richardson(0.1, 0.15, 0.3, f2(0.1), f2(0.15), f2(0.3));
  ASSERT_TRUE(r.ok) << r.note;
  EXPECT_NEAR(r.p, 2.0, 1e-9);
  EXPECT_NEAR(r.extrapolated, 3.25, 1e-9 * 3.25);
  // First order, decreasing towards the limit from above and below alike.
  auto g = [](double h) { return 10.0 - 7.0 * h; };
  const Richardson s = richardson(0.01, 0.02, 0.05, g(0.01), g(0.02), g(0.05));
  ASSERT_TRUE(s.ok) << s.note;
  EXPECT_NEAR(s.p, 1.0, 1e-9);
  EXPECT_NEAR(s.extrapolated, 10.0, 1e-9 * 10);
}

TEST(StudyRichardson, NonMonotoneAndDivergingDataAreNotInTheAsymptoticRange) {
  const Richardson a = richardson(0.1, 0.2, 0.4, 1.0, 1.2, 1.1);  // up, then down
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.note.find("not in asymptotic range"), std::string::npos) << a.note;
  EXPECT_TRUE(std::isnan(a.extrapolated));
  // Differences that grow as h shrinks: p < 0.
  const Richardson b = richardson(0.1, 0.2, 0.4, 1.0, 1.5, 1.75);
  EXPECT_FALSE(b.ok);
  EXPECT_NE(b.note.find("not in asymptotic range"), std::string::npos) << b.note;
  const Richardson c = richardson(0.1, 0.2, 0.4, 1.0, 1.0, 1.3);
  EXPECT_FALSE(c.ok);
  const Richardson d = richardson(0.2, 0.1, 0.4, 1.0, 1.1, 1.3);  // h not ascending
  EXPECT_FALSE(d.ok);
}

TEST(StudyCommand, ThreeTinyCasesInDtWriteTheTableAndAVerdict) {
  const fs::path d = test::temp_dir("study");
  const fs::path scene = d / "tiny.toml";
  {
    std::ofstream f(scene);
    f << "[ice]\nlength = 3.0\nwidth = 2.0\nthickness = 0.4\nparticle_diameter = 0.2\n\n"
      << "[ship]\nhull = \"" << test::source("assets/hulls/small-icebreaker.obj") << "\"\n"
      << "draft = 0.9\nspeed = 1.5\nstart_gap = 0.05\n\n[run]\nduration = 0.2\noutput_interval = "
         "0.02\n";
  }
  const fs::path out = d / "study";
  ASSERT_EQ(test::icedem("study " + scene.string() +
                             " --vary run.dt=1.5e-5,3e-5,6e-5 --threads 1 --out " + out.string(),
                         (d / "log.txt").string()),
            0)
      << test::slurp(d / "log.txt");
  std::ifstream f(out / "study.csv");
  std::vector<std::string> rows;
  for (std::string l; std::getline(f, l);) rows.push_back(l);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].rfind("case,run.dt,h_used,status,wall_seconds,", 0), 0u) << rows[0];
  EXPECT_NE(rows[0].find("changes_vs_finest"), std::string::npos);
  EXPECT_NE(rows[0].find("mean_resistance_stderr_N"), std::string::npos)
      << "each case's sampling noise";
  EXPECT_NE(rows[1].find("(finest case)"), std::string::npos) << rows[1];
  // Refining the step changes nothing else.
  EXPECT_NE(rows[2].find("nothing else"), std::string::npos) << rows[2];
  const std::string md = test::slurp(out / "study.md");
  EXPECT_NE(md.find("cheapest within 5% of the finest"), std::string::npos) << md;
  EXPECT_NE(md.find("cheapest within 10% of the finest"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out / "study_extrapolation.csv"));
  fs::remove_all(d);
}

// A study with --seeds 2 (two run.dt values of the tiny ship on a cover long enough for a
// steady stage, each on two starting gaps): study.csv has one row per value, whose mean
// resistance is the mean of its two runs' summary.json means (printed to 9 digits) and whose
// noise is their spread, sd / sqrt(2) = |a - b| / 2; study.md says so.
TEST(StudyCommand, SeedsFoldIntoOneCaseWhoseNoiseIsTheSpreadOfItsRealisations) {
  const fs::path d = test::temp_dir("study-seeds");
  const fs::path out = d / "study";
  ASSERT_EQ(test::icedem("study " + test::source("tests/scenes/tiny-ship.toml") +
                             test::tiny_ship_with_steady_stage() +
                             " --seeds 2"
                             " --vary run.dt=9e-5,1e-4 --jobs 2 --threads 1 --out " +
                             out.string(),
                         (d / "log.txt").string()),
            0)
      << test::slurp(d / "log.txt");
  const test::Csv c = test::read_csv(out / "study.csv");
  ASSERT_EQ(c.rows.size(), 2u) << test::slurp(out / "study.csv");
  for (size_t q = 0; q < 2; ++q) {
    double m[2];
    for (int s = 0; s < 2; ++s) {
      char name[32];
      std::snprintf(name, sizeof name, "case-%03zu", 2 * q + s);
      m[s] = nlohmann::json::parse(test::slurp(out / name / "summary.json"))["mean_resistance"];
    }
    const auto& row = c.rows[q];
    const double mean = (m[0] + m[1]) / 2;  // to 9 digits: within 5e-9 of itself
    EXPECT_NEAR(row[c.col("mean_resistance_N")], mean, 1e-8 * mean) << q;
    EXPECT_NEAR(row[c.col("mean_resistance_stderr_N")], std::abs(m[0] - m[1]) / 2, 1e-6 * m[0])
        << q;
  }
  EXPECT_NE(test::slurp(out / "study.md").find("Each case is the mean over 2 realisations"),
            std::string::npos);
  fs::remove_all(d);
}

}  // namespace
}  // namespace icedem::cli
