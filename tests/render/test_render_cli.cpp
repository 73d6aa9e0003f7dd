// `icedem render` as a user runs it: bad input gives a clear message and exit code 2; a
// short render writes frames of the requested size.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/image.h"
#include "render_test_util.h"

namespace icedem::render {
namespace {

namespace fs = std::filesystem;
using test::run;

const std::string kBin = ICEDEM_BINARY;
const std::string kScene = std::string(ICEDEM_SOURCE_DIR) + "/assets/scenes/quick.toml";

std::string tmp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("icedem_render_test_" + name);
  fs::remove_all(p);
  return p.string();
}

TEST(RenderCommand, HelpListsEveryOptionWithItsDefault) {
  std::string out;
  ASSERT_EQ(run(kBin + " render --help", &out), 0) << out;
  for (const char* o : {"--out", "--fps", "--size", "--view", "--until", "--set", "--mp4"})
    EXPECT_NE(out.find(o), std::string::npos) << o << " missing from\n" << out;
  EXPECT_NE(out.find("1280x720"), std::string::npos) << out;
}

TEST(RenderCommand, UnknownViewListsTheValidOnes) {
  std::string out;
  EXPECT_EQ(
      run(kBin + " render " + kScene + " --out " + tmp_dir("view") + " --view sideways", &out), 2);
  EXPECT_NE(out.find("sideways"), std::string::npos) << out;
  EXPECT_NE(out.find("overview, bow, top, side, under"), std::string::npos) << out;
}

TEST(RenderCommand, SizeZeroOrBeyondOsmesaIsRefused) {
  std::string out;
  EXPECT_EQ(run(kBin + " render " + kScene + " --out " + tmp_dir("size") + " --size 0x100", &out),
            2);
  EXPECT_NE(out.find("out of range"), std::string::npos) << out;
  EXPECT_EQ(
      run(kBin + " render " + kScene + " --out " + tmp_dir("size") + " --size 20000x100", &out), 2);
  EXPECT_NE(out.find("16384"), std::string::npos) << out;
  EXPECT_EQ(run(kBin + " render " + kScene + " --out " + tmp_dir("size") + " --size big", &out), 2);
  EXPECT_NE(out.find("WIDTHxHEIGHT"), std::string::npos) << out;
}

TEST(RenderCommand, UnwritableOutputFolderIsRefused) {
  std::string out;
  EXPECT_EQ(run(kBin + " render " + kScene + " --out /proc/icedem-cannot-write", &out), 2);
  EXPECT_NE(out.find("/proc/icedem-cannot-write"), std::string::npos) << out;
  // A file where the folder should be.
  const std::string f = tmp_dir("file");
  {
    std::FILE* fp = std::fopen(f.c_str(), "w");
    ASSERT_TRUE(fp);
    std::fclose(fp);
  }
  EXPECT_EQ(run(kBin + " render " + kScene + " --out " + f, &out), 2);
  fs::remove(f);
}

TEST(RenderCommand, MissingSceneAndBadKeyAreBadInput) {
  std::string out;
  EXPECT_EQ(run(kBin + " render /nonexistent/scene.toml --out " + tmp_dir("scene"), &out), 2)
      << out;
  EXPECT_EQ(
      run(kBin + " render " + kScene + " --out " + tmp_dir("scene") + " --set ice.nope=1", &out), 2)
      << out;
  EXPECT_EQ(run(kBin + " render " + kScene + " --out " + tmp_dir("scene") + " --fps 0", &out), 2)
      << out;
}

TEST(RenderCommand, WritesFramesOfTheRequestedSizeWithoutADisplay) {
  const std::string dir = tmp_dir("frames");
  std::string out;
  // t = 0 and 0.05 s: two frames, a handful of steps.
  ASSERT_EQ(run("env -u DISPLAY " + kBin + " render " + kScene + " --out " + dir +
                    " --size 200x120 --fps 20 --until 0.05 --view bow --mp4",
                &out),
            0)
      << out;
  int w = 0, h = 0;
  std::vector<uint8_t> px;
  ASSERT_TRUE(read_png(dir + "/frame_00000.png", &w, &h, &px)) << out;
  EXPECT_EQ(w, 200);
  EXPECT_EQ(h, 120);
  EXPECT_TRUE(fs::exists(dir + "/frame_00001.png")) << out;
  // Without ffmpeg on PATH, --mp4 says so and still succeeds.
  if (!fs::exists(dir + "/render.mp4")) {
    EXPECT_NE(out.find("ffmpeg"), std::string::npos) << out;
  }
  fs::remove_all(dir);
}

// The run reports where its wall time went: physics, drawing, PNG writing, as a partition
// of the total (the three parts add up to it, and their shares to 100 %).
TEST(RenderCommand, ReportsTheShareOfWallTimeSpentOnPhysicsDrawingAndPng) {
  const std::string dir = tmp_dir("shares");
  std::string out;
  ASSERT_EQ(run("env -u DISPLAY " + kBin + " render " + kScene + " --out " + dir +
                    " --size 160x100 --fps 20 --until 0.1 --view top --quiet",
                &out),
            0)
      << out;
  const auto at = out.find("wall time ");
  ASSERT_NE(at, std::string::npos) << out;
  double total = 0, phys = 0, phys_pc = 0, draw = 0, draw_pc = 0, per_frame = 0, png = 0,
         png_pc = 0;
  ASSERT_EQ(std::sscanf(
                out.c_str() + at,
                "wall time %lf s: physics %lf s (%lf%%), drawing %lf s (%lf%%, %lf ms per frame), "
                "PNG encoding and writing %lf s (%lf%%)",
                &total, &phys, &phys_pc, &draw, &draw_pc, &per_frame, &png, &png_pc),
            8)
      << out;
  EXPECT_NEAR(phys + draw + png, total, 0.015) << "printed to 0.01 s";
  EXPECT_NEAR(phys_pc + draw_pc + png_pc, 100, 1.5) << "each share rounded to 1 %";
  EXPECT_GT(phys, 0);
  EXPECT_GT(draw, 0);
  // Three frames (t = 0, 0.05, 0.1 s); drawing is printed to 0.01 s and per frame to 1 ms.
  EXPECT_NEAR(per_frame, 1e3 * draw / 3, 1e3 * 0.005 / 3 + 0.5)
      << "three frames: t = 0, 0.05, 0.1 s";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace icedem::render
