// The renderer off-screen (OSMesa): image size, content where the camera puts it, colour
// by damage, named views, a golden image, and the plot module's PNG output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/image.h"
#include "render/offscreen.h"
#include "render/plot.h"
#include "render/synthetic.h"
#include "render_test_util.h"

namespace icedem::render {
namespace {

using test::Image;
namespace fs = std::filesystem;

// 40 x 20 x 2 spheres of r = 0.15 m: 12 m x 6 m of ice, x in [0, 12]; a 6 m hull aft of it.
// kSphere is the centre of a top-layer sphere near the middle of the sheet.
const Vec3 kSphere{6.15, 0.15, 0.0};

SyntheticScene small_scene(bool damaged) {
  return make_synthetic(40, 20, 2, 0.15, 6.0, damaged);
}

Image render(const StateView& v, const Camera& cam, const RenderOptions& opt, int w, int h) {
  std::string err;
  auto canvas = OffscreenCanvas::create(w, h, &err);
  EXPECT_TRUE(canvas) << err;
  Image im;
  if (!canvas) return im;
  canvas->begin();
  canvas->draw_scene(v, cam, opt);
  canvas->end(&im.px);
  im.w = w, im.h = h;
  // ICEDEM_RENDER_TEST_DUMP=DIR keeps every image, to look at when a test fails.
  if (const char* dir = std::getenv("ICEDEM_RENDER_TEST_DUMP")) {
    static int n = 0;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    write_png(std::string(dir) + "/" + info->name() + "_" + std::to_string(n++) + ".png", w, h,
              im.px, &err);
  }
  return im;
}

Camera view_of(const StateView& v, const std::string& name, int w, int h) {
  Camera cam;
  EXPECT_TRUE(named_view(name, scene_bounds(v), double(w) / h, &cam));
  return cam;
}

bool is_ice(const std::array<int, 3>& c) {
  return c[0] > 170 && c[1] > 170 && c[2] > 170;
}
bool is_water(const std::array<int, 3>& c) {
  return c[2] > c[0] + 30 && c[0] < 90;
}
bool is_hull_topside(const std::array<int, 3>& c) {
  // Painted grey-blue: dark, with blue a little above red.
  return c[0] < 140 && c[2] >= c[0] && !is_water(c);
}

TEST(RenderOffscreen, ImageHasRequestedSizeAndIsNotBlank) {
  const SyntheticScene s = small_scene(false);
  const StateView v = s.view();
  const Image im = render(v, view_of(v, "overview", 320, 200), RenderOptions{}, 320, 200);
  ASSERT_EQ(im.px.size(), size_t(320 * 200 * 4));
  EXPECT_GT(test::distinct_colours(im), 20);
}

TEST(RenderOffscreen, TopViewPutsIceHullAndWaterWhereTheCameraDoes) {
  const SyntheticScene s = small_scene(false);
  const StateView v = s.view();
  const int w = 400, h = 240;
  const Camera cam = view_of(v, "top", w, h);
  const Image im = render(v, cam, RenderOptions{}, w, h);
  int x, y;
  // A sphere in the middle of the ice sheet.
  ASSERT_TRUE(test::project(cam, w, h, kSphere, &x, &y));
  EXPECT_TRUE(is_ice(im.at(x, y)))
      << x << "," << y << " " << im.at(x, y)[0] << " " << im.at(x, y)[1] << " " << im.at(x, y)[2];
  // Deck of the hull, midships: 3 m aft of the stem at x = 0.
  ASSERT_TRUE(test::project(cam, w, h, {-3.5, 0.0, 0.2}, &x, &y));
  EXPECT_TRUE(is_hull_topside(im.at(x, y)))
      << im.at(x, y)[0] << " " << im.at(x, y)[1] << " " << im.at(x, y)[2];
  // Open water beside the ship, well off the ice.
  ASSERT_TRUE(test::project(cam, w, h, {-3.5, 2.6, 0.0}, &x, &y));
  EXPECT_TRUE(is_water(im.at(x, y)))
      << im.at(x, y)[0] << " " << im.at(x, y)[1] << " " << im.at(x, y)[2];
  // The ship is left of the ice: +x runs to the right in the top view.
  int xs, xi;
  ASSERT_TRUE(test::project(cam, w, h, {-3.0, 0, 0}, &xs, &y));
  ASSERT_TRUE(test::project(cam, w, h, {6.0, 0, 0}, &xi, &y));
  EXPECT_LT(xs, xi);
}

TEST(RenderOffscreen, ColourByDamageFollowsTheBonds) {
  SyntheticScene s = small_scene(false);
  const int w = 320, h = 200;
  const Camera cam = view_of(s.view(), "top", w, h);
  RenderOptions opt;
  opt.field = ColorField::kDamage;
  opt.bonds = BondMode::kNone;  // the spheres' colour alone
  int x, y;
  ASSERT_TRUE(test::project(cam, w, h, kSphere, &x, &y));
  const auto before = render(s.view(), cam, opt, w, h).at(x, y);
  for (int b = 0; b < int(s.bond_i.size()); ++b) s.set_bond(b, 0.9f, 1, -1.0);
  s.refresh_particles();
  const auto after = render(s.view(), cam, opt, w, h).at(x, y);
  // Intact ice is near white; damage 0.9 is dark red on the "ice" colour map.
  EXPECT_GT(before[1], 170);
  EXPECT_LT(after[1], 120);
  EXPECT_GT(after[0], after[1] + 40);
}

TEST(RenderOffscreen, EveryNamedViewShowsSomething) {
  const SyntheticScene s = small_scene(true);
  const StateView v = s.view();
  for (const std::string& name : view_names()) {
    const Image im = render(v, view_of(v, name, 200, 120), RenderOptions{}, 200, 120);
    EXPECT_GT(test::distinct_colours(im), 12) << name;
  }
  Camera cam;
  EXPECT_FALSE(named_view("sideways", scene_bounds(v), 1.0, &cam));
}

TEST(RenderOffscreen, PickingFindsTheParticleUnderThePixel) {
  const SyntheticScene s = small_scene(false);
  const StateView v = s.view();
  const int w = 400, h = 240;
  const Camera cam = view_of(v, "overview", w, h);
  const int p = 10 * 40 + 15;  // top layer, row 10, column 15
  int x, y;
  ASSERT_TRUE(test::project(cam, w, h, v.position[p] + Vec3{0, 0, v.radius[p]}, &x, &y));
  Vec3 o, d;
  pixel_ray(cam, x, y, w, h, &o, &d);
  const int hit = pick_particle(v, o, d);
  ASSERT_GE(hit, 0);
  EXPECT_LT(norm(v.position[hit] - v.position[p]), 3 * v.radius[p]);
}

// llvmpipe is deterministic: the same scene renders to the same pixels. The golden was
// written by this test with ICEDEM_UPDATE_GOLDEN=1; small differences are tolerated so a
// Mesa update does not fail it for anti-aliasing noise.
TEST(RenderOffscreen, MatchesGoldenImage) {
  const SyntheticScene s = small_scene(true);
  const StateView v = s.view();
  const int w = 256, h = 160;
  RenderOptions opt;
  const Image im = render(v, view_of(v, "overview", w, h), opt, w, h);
  const std::string golden =
      std::string(ICEDEM_SOURCE_DIR) + "/tests/render/golden/synthetic_overview.png";
  if (std::getenv("ICEDEM_UPDATE_GOLDEN")) {
    std::string err;
    ASSERT_TRUE(write_png(golden, w, h, im.px, &err)) << err;
  }
  Image g;
  ASSERT_TRUE(read_png(golden, &g.w, &g.h, &g.px))
      << "missing " << golden << " (run with ICEDEM_UPDATE_GOLDEN=1 to write it)";
  ASSERT_EQ(g.w, w);
  ASSERT_EQ(g.h, h);
  double sum = 0;
  int off = 0;
  for (size_t i = 0; i < im.px.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(im.px[i + size_t(c)]) - int(g.px[i + size_t(c)]));
      sum += d, worst = std::max(worst, d);
    }
    if (worst > 40) ++off;
  }
  const double mean = sum / (3.0 * w * h);
  EXPECT_LT(mean, 1.5) << "mean channel difference from the golden image";
  EXPECT_LT(off, w * h / 200) << "pixels far from the golden image";
}

// The plot drawn at 480 x 320 px and read back.
Image plot_image(const PlotSpec& spec) {
  // One file per process: ctest runs the tests side by side.
  const fs::path out =
      fs::temp_directory_path() / ("icedem_test_plot_" + std::to_string(getpid()) + ".png");
  std::string err;
  EXPECT_TRUE(render_plot_png(spec, out.string(), 480, 320, &err)) << err;
  Image im;
  EXPECT_TRUE(read_png(out.string(), &im.w, &im.h, &im.px));
  fs::remove(out);
  return im;
}
// The measured series' colour (31, 119, 180), within what antialiasing and blending leave.
bool is_blue(const std::array<int, 3>& c) {
  return std::abs(c[0] - 31) < 25 && std::abs(c[1] - 119) < 25 && std::abs(c[2] - 180) < 25;
}

TEST(Plot, RendersLogLogPlotToPng) {
  PlotSpec spec;
  spec.title = "resistance vs thickness";
  spec.x_label = "h (m)";
  spec.y_label = "R (kN)";
  spec.log_x = spec.log_y = true;
  PlotSeries a, b;
  a.name = "DEM";
  b.name = "Lindqvist";
  for (int i = 0; i <= 20; ++i) {
    const double x = 0.1 * std::pow(10.0, i / 10.0);
    a.x.push_back(x), a.y.push_back(50 * std::pow(x, 1.5) * (1 + 0.1 * std::sin(i)));
    b.x.push_back(x), b.y.push_back(45 * std::pow(x, 1.6));
  }
  a.points = true;
  spec.series = {a, b};
  spec.markers.push_back({1.0, "h = 1 m", 0});
  const Image im = plot_image(spec);
  ASSERT_EQ(im.w, 480);
  ASSERT_EQ(im.h, 320);
  // Something is drawn on the white page, in the first series' colour (tab:blue) too.
  int dark = 0, blue = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      const auto c = im.at(x, y);
      if (c[0] + c[1] + c[2] < 300) ++dark;
      blue += is_blue(c);
    }
  EXPECT_GT(dark, 500);
  EXPECT_GT(blue, 100);
}

// The legend goes to the corner where it hides the least of the data: measured points (a
// dotted series) along the bottom and a dense reference line along the top put it at the top,
// over the line, even though the line has far more points; and a name longer than the plot
// is wide is cut short, so the box does not span the plot and cover the points anyway. The
// measured series must then keep at least 90 % of the pixels it has with no legend (the
// markers' edges blend with the box's border where they meet it).
TEST(Plot, LegendCoversAReferenceLineBeforeMeasuredPointsAndLongNamesAreCut) {
  PlotSpec spec;
  spec.x_min = 0, spec.x_max = 10, spec.y_min = 0, spec.y_max = 10;
  PlotSeries data, ref;
  data.name = "DEM";
  data.points = true;
  data.color = 0xFFB4771Fu;  // ABGR: (31, 119, 180)
  for (int i = 0; i <= 5; ++i) data.x.push_back(2.0 * i), data.y.push_back(0.6 + 0.05 * i);
  ref.name = "Lindqvist " + std::string(300, 'x');
  ref.color = 0xFF2827D6u;  // ABGR: (214, 39, 40)
  for (int i = 0; i <= 40; ++i) ref.x.push_back(0.25 * i), ref.y.push_back(9.4);
  spec.series = {data, ref};
  auto blue_pixels = [&](bool legend) {
    spec.legend = legend;
    const Image im = plot_image(spec);
    int n = 0;
    for (int y = 0; y < im.h; ++y)
      for (int x = 0; x < im.w; ++x) n += is_blue(im.at(x, y));
    return n;
  };
  const int bare = blue_pixels(false), with_legend = blue_pixels(true);
  ASSERT_GT(bare, 200);
  EXPECT_GE(with_legend, 0.9 * bare) << "the legend hides the measured points";
}

// Measured points in all four corners leave no corner free: the y range, the data's own,
// grows upwards until the box fits above the points, so all five stay visible. Counted as
// separate blue blobs: the five points, and with the legend its own swatch, a sixth (a point
// under the box is washed pale and no longer counts). In the old placement the box sat on a
// corner's point.
TEST(Plot, LegendGetsHeadroomAboveTheDataWhenEveryCornerHoldsMeasuredPoints) {
  PlotSpec spec;
  spec.x_min = 0, spec.x_max = 10;
  PlotSeries data, ref;
  data.name = "DEM";
  data.points = true;
  data.line = false;
  data.color = 0xFFB4771Fu;  // ABGR: (31, 119, 180)
  data.x = {0.3, 9.7, 0.3, 9.7, 5};
  data.y = {0, 0, 10, 10, 7};  // the middle one off the reference line, which would split it
  ref.name = "a reference curve with a long name";
  ref.color = 0xFF2827D6u;
  ref.x = {0, 10};
  ref.y = {2, 8};
  spec.series = {data, ref};
  auto blue_blobs = [&](bool legend) {
    spec.legend = legend;
    const Image im = plot_image(spec);
    std::vector<char> blue(size_t(im.w) * size_t(im.h), 0);
    for (int y = 0; y < im.h; ++y)
      for (int x = 0; x < im.w; ++x)
        blue[size_t(y) * size_t(im.w) + size_t(x)] = is_blue(im.at(x, y));
    int blobs = 0;  // 8-connected components, by flood fill
    std::vector<std::pair<int, int>> stack;
    for (int y0 = 0; y0 < im.h; ++y0)
      for (int x0 = 0; x0 < im.w; ++x0) {
        if (!blue[size_t(y0) * size_t(im.w) + size_t(x0)]) continue;
        ++blobs;
        stack = {{x0, y0}};
        blue[size_t(y0) * size_t(im.w) + size_t(x0)] = 0;
        while (!stack.empty()) {
          const auto [x, y] = stack.back();
          stack.pop_back();
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int u = x + dx, v = y + dy;
              if (u < 0 || v < 0 || u >= im.w || v >= im.h) continue;
              char& b = blue[size_t(v) * size_t(im.w) + size_t(u)];
              if (b) b = 0, stack.push_back({u, v});
            }
        }
      }
    return blobs;
  };
  EXPECT_EQ(blue_blobs(false), 5);
  EXPECT_EQ(blue_blobs(true), 6) << "the legend hides a corner's point";
}

TEST(Plot, RefusesBadSizeAndUnwritablePath) {
  PlotSpec spec;
  spec.series.push_back({"a", {0, 1}, {0, 1}, 0, 1.5f, false, true, 0});
  std::string err;
  EXPECT_FALSE(render_plot_png(spec, "/tmp/x.png", 0, 100, &err));
  EXPECT_NE(err.find("out of range"), std::string::npos) << err;
  err.clear();
  EXPECT_FALSE(render_plot_png(spec, "/nonexistent-dir/x.png", 100, 100, &err));
  EXPECT_NE(err.find("cannot write"), std::string::npos) << err;
}

TEST(Plot, HelpersGiveNiceTicksAndTrailingMeans) {
  const auto t = nice_ticks(0, 10, 5);
  ASSERT_GE(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t[0], 0);
  EXPECT_DOUBLE_EQ(t[1], 2);
  EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
  const auto m = running_mean({0, 1, 2, 3, 4}, {0, 2, 4, 6, 8}, 1.0);
  EXPECT_DOUBLE_EQ(m[0], 0);
  EXPECT_DOUBLE_EQ(m[1], 1);  // mean of x in [0, 1]
  EXPECT_DOUBLE_EQ(m[4], 7);  // mean of x in [3, 4]
}

// A log axis labels its decades, and 2 and 5 x 10^k when it spans under two decades; one
// narrower than from one of those to the next (a study whose cases all took 21 s to 23 s)
// must still show numbers: then the linear axis's ticks inside the range.
TEST(Plot, ALogAxisLabelsDecadesAndANarrowRangeStillGetsNumbers) {
  std::vector<double> major, minor;
  log_ticks(0.5, 2000, 5, &major, &minor);
  EXPECT_EQ(major, (std::vector<double>{1, 10, 100, 1000}));
  log_ticks(3, 80, 5, &major, &minor);
  EXPECT_EQ(major, (std::vector<double>{5, 10, 20, 50}));
  EXPECT_FALSE(minor.empty());
  log_ticks(21.1, 23.3, 5, &major, &minor);
  ASSERT_GE(major.size(), 2u) << "no label on an axis from 21.1 to 23.3";
  for (double t : major) {
    EXPECT_GE(t, 21.1);
    EXPECT_LE(t, 23.3);
  }
}

}  // namespace
}  // namespace icedem::render
