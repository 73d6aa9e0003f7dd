// The resistance by component (issue 14 item 2): by hull region (geometry/hull_regions.h)
// and by the state of the ice that pushes (analysis/level_ice.h), in forces.csv and
// summary.json; and what a run without a steady stage says instead of a mean (item 1).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/level_ice.h"
#include "geometry/hull_generator.h"
#include "geometry/hull_regions.h"
#include "mesh_helpers.h"
#include "run_helpers.h"

namespace icedem::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::array<double, kHullRegions> region_areas(const TriMesh& m, const std::vector<uint8_t>& r) {
  std::array<double, kHullRegions> a{};
  for (int t = 0; t < m.size(); ++t) a[r[t]] += triangle_area(m, t);
  return a;
}

// A box 20 m long, 6 m wide, 4 m deep, floating at 2 m draft: full beam from end to end, so
// x_fwd and x_aft are its ends. The front face is bow, the back face stern, the bottom bottom;
// the wall sides and the deck (facing up, not down) are sides. Exact areas.
TEST(HullRegions, BoxHullPutsEachFaceInItsRegionWithItsArea) {
  const TriMesh m = box({-10, -3, 0}, {10, 3, 4});
  const auto r = hull_regions(m, 2.0);
  const auto a = region_areas(m, r);
  EXPECT_DOUBLE_EQ(a[kRegionBow], 6.0 * 4.0);
  EXPECT_DOUBLE_EQ(a[kRegionStern], 6.0 * 4.0);
  EXPECT_DOUBLE_EQ(a[kRegionBottom], 20.0 * 6.0);
  EXPECT_DOUBLE_EQ(a[kRegionSides], 2 * 20.0 * 4.0 + 20.0 * 6.0);
}

// The generated icebreaker (160 m x 27 m, 14 m deep, 9 m draft, phi = alpha = 30 deg):
// - every face turned forward (n_x > 1/2) is bow, and nothing forward of full beam is not;
// - the transom (the faces turned aft) is the stern, of area B H;
// - the bottom region is the flat bottom (the keel section z = 0) aft of x_fwd, the full
//   beam at the water line. The keel section is the rectangle B wide from the transom to the
//   keel's shoulder, d / tan(phi) aft of x_fwd (d the draft), and forward of it the wedge of
//   half-width tan(alpha) (x_stem0 - x), x_stem0 = x_fwd + (B/2) / tan(alpha) - d / tan(phi).
//   So its area is B (x_fwd - d / tan phi - x_min) + tan(alpha) ((B/2 / tan alpha)^2 -
//   (x_stem0 - x_fwd)^2), to within the triangles that straddle x_fwd, assigned by their
//   centroid: a strip one cell (1.5 m) long across the wedge, whose width there is
//   2 tan(alpha) (x_stem0 - x_fwd) (9.0 m on this hull).
TEST(HullRegions, WedgeHullHasItsBowForwardOfFullBeamAndItsFlatBottomUnderTheMidbody) {
  HullSpec spec;
  const TriMesh m = generate_hull(spec);
  const auto r = hull_regions(m, spec.draft);
  const WaterlineExtent w = waterline_extent(m, spec.draft);
  double transom = 0, x_min = INFINITY;
  for (const Vec3& v : m.vertices) x_min = std::min(x_min, v.x);
  for (int t = 0; t < m.size(); ++t) {
    const Vec3 n = triangle_normal(m, t);
    const auto& tri = m.tris[t];
    const double cx = (m.vertices[tri[0]].x + m.vertices[tri[1]].x + m.vertices[tri[2]].x) / 3;
    if (n.x > 0.5 || cx >= w.x_full_beam) {
      EXPECT_EQ(r[t], kRegionBow) << "triangle " << t;
    }
    if (n.x < -0.5) {
      EXPECT_EQ(r[t], kRegionStern) << "triangle " << t;
      transom += triangle_area(m, t);
    }
  }
  const auto a = region_areas(m, r);
  EXPECT_NEAR(transom, spec.beam * spec.depth, 1e-9 * spec.beam * spec.depth);
  EXPECT_NEAR(a[kRegionStern], spec.beam * spec.depth, 1e-9 * spec.beam * spec.depth);
  const double deg = kPi / 180, tphi = std::tan(spec.stem_angle_deg * deg),
               talpha = std::tan(spec.entrance_angle_deg * deg), half = spec.beam / 2;
  const double shoulder_run = half / talpha, rake = spec.draft / tphi;
  const double bottom =
      spec.beam * (w.x_full_beam - rake - x_min) +
      talpha * (shoulder_run * shoulder_run - (shoulder_run - rake) * (shoulder_run - rake));
  EXPECT_NEAR(a[kRegionBottom], bottom, 2 * talpha * (shoulder_run - rake) * spec.cell);
  EXPECT_GT(a[kRegionSides], 0);
}

// Six spheres: 0-1-2 bonded in a chain with 0 held by the boundary, 3-4 bonded and not
// held, 5 alone. The chain is level ice, the rest broken; a break between 1 and 2 cuts 2
// off; a softening bond still joins.
TEST(LevelIce, SpheresJoinedToTheHeldBandAreLevelIceAndPiecesCutFromItAreBroken) {
  Particles P;
  P.resize(6);
  P.flags[0] = kBoundary;
  Bonds B;
  B.resize(3);
  B.i = {0, 1, 3};
  B.j = {1, 2, 4};
  B.state = {kIntact, kSoftening, kIntact};
  analysis::LevelIceLabels L;
  L.reserve(P.size());
  L.update(P, B);
  for (int p : {0, 1, 2}) EXPECT_EQ(L.state(p), analysis::kLevelIce) << p;
  for (int p : {3, 4, 5}) EXPECT_EQ(L.state(p), analysis::kBrokenIce) << p;
  B.state[1] = kBroken;
  L.update(P, B);
  EXPECT_EQ(L.state(1), analysis::kLevelIce);
  EXPECT_EQ(L.state(2), analysis::kBrokenIce);
}

// No held band (the boundary off, or every band sphere released): the largest piece is the
// level ice; of two equal ones, the piece holding the smaller particle index.
TEST(LevelIce, WithoutAHeldBandTheLargestPieceIsTheLevelIce) {
  Particles P;
  P.resize(7);
  Bonds B;
  B.resize(4);
  B.i = {0, 2, 3, 5};
  B.j = {1, 3, 4, 6};
  B.state = {kIntact, kIntact, kIntact, kIntact};  // pieces {0,1}, {2,3,4}, {5,6}
  analysis::LevelIceLabels L;
  L.update(P, B);
  for (int p = 0; p < 7; ++p)
    EXPECT_EQ(L.state(p), p >= 2 && p <= 4 ? analysis::kLevelIce : analysis::kBrokenIce) << p;
  B.state[2] = kBroken;  // {2,3} and {4}: now {0,1} and {2,3} tie, and {0,1} holds particle 0
  L.update(P, B);
  for (int p = 0; p < 7; ++p)
    EXPECT_EQ(L.state(p), p <= 1 ? analysis::kLevelIce : analysis::kBrokenIce) << p;
}

json read_json(const fs::path& p) {
  return json::parse(slurp(p));
}

// The tiny ship scene as given (0.8 s on a 4 m cover) ends before its shoulder is in the ice:
// no steady stage. Its summary says why and what would give one; run again with those
// figures, it has one.
class TinyShipStages : public ::testing::Test {
 protected:
  // The two runs are made once for the suite's three test processes (shared_runs); each
  // process reads their exit codes and figures back from the folder.
  static void SetUpTestSuite() {
    dir_ = new fs::path(shared_runs("no-steady", [](const fs::path& d) {
      const std::string scene = source("tests/scenes/tiny-ship.toml");
      const int code_short = icedem("run " + scene + " --threads 1 --out " + (d / "short").string(),
                                    (d / "short.log").string());
      int code_long = -1;
      double length = 0, duration = 0;
      if (code_short == 0) {
        const json s = read_json(d / "short" / "summary.json");
        if (s["no_steady_stage"].is_object()) {
          length = s["no_steady_stage"]["needs_ice_length_m"];
          duration = s["no_steady_stage"]["needs_duration_s"];
          code_long = icedem("run " + scene + " --threads 1 --set ice.length=" + exact(length) +
                                 " --set run.duration=" + exact(duration) + " --out " +
                                 (d / "long").string(),
                             (d / "long.log").string());
        }
      }
      std::ofstream(d / "codes.txt") << code_short << " " << code_long << " " << exact(length)
                                     << " " << exact(duration) << "\n";
    }));
    std::ifstream(*dir_ / "codes.txt") >> code_short_ >> code_long_ >> need_length_ >>
        need_duration_;
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path* dir_;
  static int code_short_, code_long_;
  static double need_length_, need_duration_;
};
fs::path* TinyShipStages::dir_ = nullptr;
int TinyShipStages::code_short_ = -1;
int TinyShipStages::code_long_ = -1;
double TinyShipStages::need_length_ = 0;
double TinyShipStages::need_duration_ = 0;

// The short run: no mean, a reason, the figures that would give a steady stage (more than the
// scene's own 4 m and 0.8 s), and the mean while the stem is in the ice, which is the mean of
// forces.csv's rows with 0 <= stem travel <= the cover's length (to the 9 digits it prints).
TEST_F(TinyShipStages, RunWithoutASteadyStageSaysWhyAndTheCoverAndDurationThatWouldGiveOne) {
  ASSERT_EQ(code_short_, 0) << slurp(*dir_ / "short.log");
  const json s = read_json(*dir_ / "short" / "summary.json");
  EXPECT_TRUE(s["mean_resistance"].is_null());
  ASSERT_TRUE(s["no_steady_stage"].is_object());
  const std::string reason = s["no_steady_stage"]["reason"];
  EXPECT_FALSE(reason.empty());
  // The terminal says it too, with the reason.
  EXPECT_NE(slurp(*dir_ / "short.log").find("no steady stage: " + reason), std::string::npos);
  EXPECT_GT(need_length_, 4.0);
  EXPECT_GT(need_duration_, 0.8);
  const Csv f = read_csv(*dir_ / "short" / "forces.csv");
  double sum = 0;
  int n = 0;
  for (const auto& row : f.rows) {
    const double s_m = row[f.col("stem_travel")];
    if (s_m >= 0 && s_m <= 4.0) sum += row[f.col("resistance")], ++n;
  }
  ASSERT_GT(n, 0);
  const double contact_mean = s["contact_mean_resistance"];
  EXPECT_GT(contact_mean, 0);
  EXPECT_NEAR(contact_mean, sum / n, 1e-8 * std::abs(contact_mean));
}

TEST_F(TinyShipStages, RunGivenTheFiguresItNamedHasASteadyStage) {
  ASSERT_EQ(code_long_, 0) << slurp(*dir_ / "long.log");
  const json s = read_json(*dir_ / "long" / "summary.json");
  EXPECT_TRUE(s["no_steady_stage"].is_null());
  ASSERT_TRUE(s["mean_resistance"].is_number());
  const double t0 = s["stages"]["steady"][0], t1 = s["stages"]["steady"][1];
  EXPECT_GE(t1 - t0, 0.1 * need_duration_);  // the stage rule's min_steady_fraction
  // That steady stage is the bow's only: the 10 m hull's waterline, 10 m - (1.5 - 0.9) m /
  // tan 30 deg = 8.961 m, is never all in the ice. The run says so, and that the whole hull
  // needs the stem to reach L_wl by 90 % of the record: D >= (gap + L_wl) / (0.9 v), with the
  // scene's gap 0.05 m and v = 1.5 m/s, rounded up to 0.01 s.
  EXPECT_EQ(s["steady_basis"], "bow in ice");
  const double l_wl = 10.0 - 0.6 / std::tan(kPi / 6);
  EXPECT_NEAR(s["whole_hull_needs"]["waterline_length_m"].get<double>(), l_wl, 1e-6);
  EXPECT_DOUBLE_EQ(s["whole_hull_needs"]["duration_s"].get<double>(),
                   std::ceil(100 * (0.05 + l_wl) / (0.9 * 1.5)) / 100);
  EXPECT_GT(s["whole_hull_needs"]["ice_length_m"].get<double>(), l_wl);
  EXPECT_NE(slurp(*dir_ / "long.log").find("the steady stage is the bow in the ice only"),
            std::string::npos);
}

// The components sum to the resistance: in every row of forces.csv (each of the 4 + 1 printed
// numbers rounded to 9 significant digits, so within 1e-8 of the sum of their sizes) and in
// summary.json's steady-stage tables (means of the same rows, in double: 1e-9 of the mean).
// Before any bond breaks, every sphere is joined to the held band: all of the load is level
// ice; once pieces are broken off, some of it is theirs.
TEST_F(TinyShipStages, ResistanceByRegionAndByIceStateSumToTheResistance) {
  ASSERT_EQ(code_long_, 0) << slurp(*dir_ / "long.log");
  const Csv f = read_csv(*dir_ / "long" / "forces.csv");
  ASSERT_TRUE(f.finite) << f.first_bad;
  bool loaded_intact = false, broken_load = false;
  for (const auto& row : f.rows) {
    const double total = row[f.col("resistance")];
    double regions = 0, size_r = std::abs(total), states = 0, size_s = std::abs(total);
    for (const char* name : kHullRegionNames) {
      const double v = row[f.col(std::string("resistance_") + name)];
      regions += v, size_r += std::abs(v);
    }
    for (const char* name : analysis::kIceStateNames) {
      const double v = row[f.col(std::string("resistance_") + name)];
      states += v, size_s += std::abs(v);
    }
    EXPECT_NEAR(regions, total, 1e-8 * size_r + 1e-9) << "t = " << row[f.col("t")];
    EXPECT_NEAR(states, total, 1e-8 * size_s + 1e-9) << "t = " << row[f.col("t")];
    if (row[f.col("bonds_broken")] == 0 && total != 0) {
      loaded_intact = true;
      EXPECT_EQ(row[f.col("resistance_level")], total) << "t = " << row[f.col("t")];
    }
    if (row[f.col("resistance_broken")] != 0) broken_load = true;
  }
  EXPECT_TRUE(loaded_intact);
  EXPECT_TRUE(broken_load);
  const json s = read_json(*dir_ / "long" / "summary.json");
  const double mean = s["mean_resistance"];
  for (const char* table : {"resistance_by_region", "resistance_by_ice_state"}) {
    double sum = 0;
    for (const auto& [name, v] : s[table].items()) sum += v.get<double>();
    EXPECT_NEAR(sum, mean, 1e-9 * std::abs(mean)) << table;
  }
}

}  // namespace
}  // namespace icedem::test
