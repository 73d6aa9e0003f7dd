// The parametric hull's stern run (geometry/hull_generator.h): the aft body narrows and rises
// linearly, so its submerged volume has a closed form, and a run that does not fit is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/hull_generator.h"
#include "ship/hydrostatics.h"

namespace icedem {
namespace {

double displaced(const TriMesh& m, double draft) {
  return submerged(m, Mat3{}, Vec3{}, draft).volume;
}

// Over the run of length L_r the half-beam is b (1 - a f) and the bottom is at R f, f = 0 at
// the run's start and 1 at the transom (a = 1 - B_t / B). Below the draft T (R < T) the run
// keeps L_r 2 b int_0^1 (1 - a f)(T - R f) df = L_r 2 b (T - (a T + R) / 2 + a R / 3) of the
// L_r 2 b T the wall-sided hull had there. The map is linear in x and keeps the sides vertical
// and the bottom planar, so the mesh is that solid exactly: the volumes agree to rounding
// (1e-9 of the hull's volume).
TEST(HullGenerator, SternRunRemovesTheVolumeOfItsLinearTaperAndRise) {
  HullSpec s;
  s.length = 167, s.beam = 22.6, s.depth = 13.5, s.draft = 9;
  const double v0 = displaced(generate_hull(s), s.draft);
  for (const double rise : {0.0, 4.0, 8.0}) {
    s.stern_run = 55, s.transom_beam = 15, s.transom_rise = rise;
    const TriMesh m = generate_hull(s);
    const double b = 0.5 * s.beam, a = 1 - s.transom_beam / s.beam, t = s.draft;
    const double removed = s.stern_run * 2 * b * ((a * t + rise) / 2 - a * rise / 3);
    EXPECT_NEAR(displaced(m, s.draft), v0 - removed, 1e-9 * v0) << "rise " << rise;
    // The transom is B_t wide and its lower edge at the rise.
    double y_max = 0, z_min = s.depth;
    for (const Vec3& p : m.vertices)
      if (p.x < -0.5 * s.length + 1e-9)
        y_max = std::max(y_max, std::abs(p.y)), z_min = std::min(z_min, p.z);
    EXPECT_NEAR(y_max, 0.5 * s.transom_beam, 1e-12) << "rise " << rise;
    EXPECT_NEAR(z_min, rise, 1e-12) << "rise " << rise;
  }
  // The bow is untouched: the same stem and full-beam point at the water line.
  const WaterlineExtent w0 = waterline_extent(generate_hull(HullSpec{}), 9);
  HullSpec r;
  r.stern_run = 40, r.transom_beam = 20;
  const WaterlineExtent w1 = waterline_extent(generate_hull(r), 9);
  EXPECT_DOUBLE_EQ(w1.x_max, w0.x_max);
  EXPECT_DOUBLE_EQ(w1.x_full_beam, w0.x_full_beam);
  // Full beam (99 % of it, on the water line's sampled points) ends where the run begins, or
  // within the run where the taper has taken 1 % of the half-beam: 0.01 b L_r / (b - b_t).
  EXPECT_LE(w1.x_full_beam_aft, -80 + 40 + 1e-9);
  EXPECT_GE(w1.x_full_beam_aft, -80 + 40 - 0.01 * 13.5 * 40 / 3.5 - 1e-9);
}

TEST(HullGenerator, SternRunThatDoesNotFitIsRefusedSayingWhy) {
  const struct {
    double run, beam, rise;
    const char* says;
  } bad[] = {{150, 0, 0, "reaches into the bow"},
             {40, 30, 0, "wider than the beam"},
             {40, 0, 14, "not below the deck"},
             {0, 20, 0, "needs a stern run"},
             {-1, 0, 0, ">= 0"}};
  for (const auto& c : bad) {
    HullSpec s;
    s.stern_run = c.run, s.transom_beam = c.beam, s.transom_rise = c.rise;
    try {
      generate_hull(s);
      ADD_FAILURE() << c.says << ": not refused";
    } catch (const MeshError& e) {
      EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace icedem
