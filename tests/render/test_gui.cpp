// The window under xvfb-run: opens, runs frames of a scene and writes a screenshot; its
// scripted mode drives every control (play, pause, step, reset, speed, views, colour,
// parameter rebuild, scene picker, picking, help, screenshot) and logs the state after each.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "render/image.h"
#include "render_test_util.h"

namespace icedem::render {
namespace {

namespace fs = std::filesystem;

// Prefix of every window run. In the sanitizer build (scripts/test-sanitize.sh) the GLX driver
// that GLFW loads with dlopen, and unloads in glfwTerminate, leaves two 56-byte blocks whose
// allocating library is gone by the time LeakSanitizer looks, so no suppression can name it.
// Leak checking is therefore off for the window binary alone; ASan's memory-error checks and
// UBSan stay on, and the renderer it shares with `icedem render` is leak-checked by the
// off-screen tests. Outside the sanitizer build the variable is read by nothing.
const std::string kXvfb = "ASAN_OPTIONS=detect_leaks=0 xvfb-run -a -s '-screen 0 640x480x24' ";

TEST(Gui, OpensUnderXvfbRunsFramesAndWritesAScreenshot) {
  std::string out;
  if (test::run("command -v xvfb-run", &out) != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path gui = fs::path(ICEDEM_BINARY).parent_path() / "gui" / "icedem-gui";
  if (!fs::exists(gui))
    GTEST_SKIP() << gui << " is not built (cmake --build ... --target icedem-gui)";
  const fs::path shot = fs::temp_directory_path() / "icedem_gui_test.png";
  fs::remove(shot);
  const std::string scene = std::string(ICEDEM_SOURCE_DIR) + "/assets/scenes/quick.toml";
  const int rc =
      test::run(kXvfb + gui.string() + " " + scene +
                    " --size 480x320 --frames 5 --view top --screenshot " + shot.string(),
                &out);
  ASSERT_EQ(rc, 0) << out;
  test::Image im;
  ASSERT_TRUE(read_png(shot.string(), &im.w, &im.h, &im.px)) << out;
  EXPECT_EQ(im.w, 480);
  EXPECT_EQ(im.h, 320);
  EXPECT_GT(test::distinct_colours(im), 20);
  fs::remove(shot);
}

TEST(Gui, BadArgumentsExitWithCode2) {
  const fs::path gui = fs::path(ICEDEM_BINARY).parent_path() / "gui" / "icedem-gui";
  if (!fs::exists(gui)) GTEST_SKIP() << gui << " is not built";
  std::string out;
  EXPECT_EQ(test::run(gui.string() + " --view nowhere", &out), 2);
  EXPECT_NE(out.find("overview"), std::string::npos) << out;
  // A script action that does not exist, or lacks its argument, is named before any window opens.
  EXPECT_EQ(test::run(gui.string() + " --script 'pause; jump 3'", &out), 2);
  EXPECT_NE(out.find("action 2 'jump 3': unknown action"), std::string::npos) << out;
  EXPECT_EQ(test::run(gui.string() + " --script 'step'", &out), 2);
  EXPECT_NE(out.find("expects N steps"), std::string::npos) << out;
}

namespace {
// The log line of script action `n` (1-based): "icedem-gui: script n '...': t = ..., ...".
std::string script_line(const std::string& log, int n) {
  std::istringstream in(log);
  const std::string head = "icedem-gui: script " + std::to_string(n) + " '";
  for (std::string l; std::getline(in, l);)
    if (l.rfind(head, 0) == 0) return l;
  return "";
}
double number_after(const std::string& line, const std::string& key) {
  const auto at = line.find(key);
  return at == std::string::npos ? NAN : std::stod(line.substr(at + key.size()));
}
long long steps_of(const std::string& line) {
  const auto at = line.find("steps ");
  return at == std::string::npos ? -1 : std::stoll(line.substr(at + 6));
}
}  // namespace

// The --frames summary gives the rate (simulated time over wall time) up to the frame that
// saw the run reach run.duration, not over the idle frames after it: a scene of 20 steps
// (2 ms) ends within the first frames of 120, so the rate over all 120 frames would be several
// times lower than the rate up to the end, which is what scripts/bench-demos.sh reports.
TEST(Gui, FramesSummaryGivesTheRateUpToTheEndOfTheRun) {
  std::string out;
  if (test::run("command -v xvfb-run", &out) != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path gui = fs::path(ICEDEM_BINARY).parent_path() / "gui" / "icedem-gui";
  if (!fs::exists(gui)) GTEST_SKIP() << gui << " is not built";
  const fs::path shot = fs::temp_directory_path() / "icedem_gui_rate_test.png";
  const std::string scene = std::string(ICEDEM_SOURCE_DIR) + "/assets/scenes/quick.toml";
  ASSERT_EQ(test::run(kXvfb + gui.string() + " " + scene +
                          " --size 320x240 --frames 120 --speed 1000 --threads 1 --set "
                          "run.duration=0.002 --set run.output_interval=0.001 --screenshot " +
                          shot.string(),
                      &out),
            0)
      << out;
  fs::remove(shot);
  const auto at = out.find("icedem-gui: 120 frames in ");
  ASSERT_NE(at, std::string::npos) << out;
  const std::string line = out.substr(at, out.find('\n', at) - at);
  const double wall = number_after(line, "frames in ");
  const double simulated = number_after(line, "simulated ");
  const double rate = number_after(line, "s (");
  EXPECT_NE(line.find("up to run.duration"), std::string::npos) << line;
  EXPECT_GE(simulated, 0.002) << line;  // the window steps in batches, so it may pass the end
  EXPECT_GT(rate, 2 * simulated / wall)
      << "the rate is diluted by the frames after the end: " << line;
}

// Each log line shows the state when its action is taken. A window-side effect (view, colour,
// pick, help, speed) shows in the next line; an effect the simulation thread carries out
// (pause, step, rebuild, reset, scene) shows in the line after the `wait` that follows it.
TEST(Gui, ScriptDrivesEveryControlAndTheStateFollows) {
  std::string out;
  if (test::run("command -v xvfb-run", &out) != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path gui = fs::path(ICEDEM_BINARY).parent_path() / "gui" / "icedem-gui";
  if (!fs::exists(gui)) GTEST_SKIP() << gui << " is not built";
  const fs::path shot = fs::temp_directory_path() / "icedem_gui_script.png";
  fs::remove(shot);
  const std::string scene = std::string(ICEDEM_SOURCE_DIR) + "/assets/scenes/quick.toml";
  const std::vector<std::string> actions = {"wait 3",
                                            "pause",
                                            "wait 30",
                                            "step 3",
                                            "wait 30",
                                            "pick 240 160",
                                            "color speed",
                                            "view bow",
                                            "help",
                                            "speed 0.5",
                                            "set ice.particle_diameter=0.4",
                                            "wait 60",
                                            "play",
                                            "wait 30",
                                            "pause",
                                            "wait 10",
                                            "reset",
                                            "wait 30",
                                            "scene demo-small-ship.toml",
                                            "wait 60",
                                            "screenshot " + shot.string(),
                                            "orbit 100 -20",
                                            "pan 50 0",
                                            "zoom 2",
                                            "play"};
  std::string script;
  for (const auto& a : actions) script += a + "; ";
  const int rc = test::run(kXvfb + gui.string() + " " + scene +
                               " --size 480x320 --view top --threads 1 --script '" + script + "'",
                           &out);
  ASSERT_EQ(rc, 0) << out;
  std::vector<std::string> line(actions.size() + 1);
  for (size_t k = 1; k <= actions.size(); ++k) {
    line[k] = script_line(out, int(k));
    ASSERT_FALSE(line[k].empty()) << "no log line for action " << k << "\n" << out;
  }
  EXPECT_NE(line[1].find("playing"), std::string::npos) << "a script starts the run playing";
  EXPECT_NE(line[4].find("paused"), std::string::npos) << line[4];  // 'pause', 'wait 30'
  EXPECT_EQ(steps_of(line[6]) - steps_of(line[4]), 3) << line[4] << "\n"
                                                      << line[6];        // 'step 3', 'wait 30'
  EXPECT_EQ(line[6].find("selected -1"), std::string::npos) << line[6];  // before the pick: none
  EXPECT_EQ(line[7].find("selected -1"), std::string::npos)
      << "the top view's centre is ice: " << line[7];
  EXPECT_NE(line[8].find("colour speed"), std::string::npos) << line[8];
  EXPECT_NE(line[9].find("view bow"), std::string::npos) << line[9];
  EXPECT_NE(line[10].find("help on"), std::string::npos) << line[10];
  EXPECT_NE(line[11].find("speed 0.5"), std::string::npos) << line[11];
  // The rebuild with 0.4 m spheres: one layer through the 0.4 m ice, 30 x 15 spheres, none
  // removed (quick.toml's hull starts 0.3 m short of the ice; `icedem scene check` agrees).
  // (Until inside_hull's shared-edge fix, a ray through a mesh edge made one sphere here count
  // as inside the hull, and this said 449.)
  EXPECT_NE(line[13].find("particles 450,"), std::string::npos) << line[13];
  EXPECT_GT(steps_of(line[15]), 0) << "played after the rebuild: " << line[15];
  EXPECT_EQ(steps_of(line[19]), 0) << "reset (while paused) returns to t = 0: " << line[19];
  EXPECT_NE(line[21].find("scene demo-small-ship.toml"), std::string::npos) << line[21];
  EXPECT_EQ(line[21].find("particles 450,"), std::string::npos)
      << "the picked scene has its own cover";
  // The mouse camera, by the same calls the mouse handler makes; each line shows the camera
  // after its own action. Orbit: yaw -= 0.008 rad per pixel, pitch += 0.008 per pixel (printed
  // to 1e-5). Pan of 50 px moves the target by 50 pixel sizes at its depth, 2 d tan(fov/2) / h
  // each (fov 0.7 rad, h the framebuffer height). Zoom: distance x 0.88 per wheel step.
  const double yaw0 = number_after(line[21], "yaw "), pitch0 = number_after(line[21], "pitch ");
  EXPECT_NEAR(number_after(line[22], "yaw "), yaw0 - 0.8, 2e-5) << line[21] << "\n" << line[22];
  EXPECT_NEAR(number_after(line[22], "pitch "), pitch0 - 0.16, 2e-5) << line[22];
  const double d = number_after(line[23], "distance "), h = number_after(line[23], "fb 480x");
  const double tx0 = number_after(line[22], "target ("), tx1 = number_after(line[23], "target (");
  const auto ty = [&](const std::string& l) {
    return std::stod(l.substr(l.find(", ", l.find("target (")) + 2));
  };
  const double moved = std::hypot(tx1 - tx0, ty(line[23]) - ty(line[22]));
  EXPECT_NEAR(moved, 50 * 2 * d * std::tan(0.35) / h, 1e-4 + 1e-3 * moved) << line[22] << "\n"
                                                                           << line[23];
  EXPECT_NEAR(number_after(line[24], "distance ") / d, 0.88 * 0.88, 1e-5) << line[24];
  test::Image im;
  ASSERT_TRUE(read_png(shot.string(), &im.w, &im.h, &im.px)) << out;
  EXPECT_EQ(im.w, 480);
  EXPECT_EQ(im.h, 320);
  fs::remove(shot);
}

// A run that diverges stops and says why. With the hull started at the ice edge
// (ship.start_gap = 0) and run.speed_limit = 0.05 m/s, the quick scene's ice passes the limit
// by t = 0.100 s (`icedem run` with the same keys exits 3 there, at its row check after step 1001;
// 0.080 s before issue 13 gave the spheres their cells' mass, which the hull accelerates more
// slowly). The log then reads paused with the reason, and the screenshot carries the banner, drawn
// in (120, 20, 20) at 92 % over the scene; the control run, the same without the limit, has almost
// none of that red. The 480 x 320 window gets at least a 300 x 40 px banner, so 5000 px is a safe
// floor. The screenshot waits for the 1500 steps (a script action waits for the steps before it),
// then two frames for their snapshot to be drawn.
int banner_pixels(const test::Image& im) {
  int n = 0;
  for (int y = 0; y < im.h; ++y)
    for (int x = 0; x < im.w; ++x) {
      const auto c = im.at(x, y);
      n += c[0] >= 95 && c[0] <= 140 && c[1] <= 45 && c[2] <= 45;
    }
  return n;
}

TEST(Gui, ADivergedRunStopsAndItsBannerSaysWhy) {
  std::string out;
  if (test::run("command -v xvfb-run", &out) != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path gui = fs::path(ICEDEM_BINARY).parent_path() / "gui" / "icedem-gui";
  if (!fs::exists(gui)) GTEST_SKIP() << gui << " is not built";
  const std::string scene = std::string(ICEDEM_SOURCE_DIR) + "/assets/scenes/quick.toml";
  int red[2] = {0, 0};
  for (int diverge = 0; diverge < 2; ++diverge) {
    const fs::path shot =
        fs::temp_directory_path() / ("icedem_gui_diverge" + std::to_string(diverge) + ".png");
    fs::remove(shot);
    const std::string script = "pause; step 1500; wait 2; screenshot " + shot.string() + "; wait 2";
    const int rc = test::run(kXvfb + gui.string() + " " + scene + " --set ship.start_gap=0" +
                                 (diverge ? " --set run.speed_limit=0.05" : "") +
                                 " --size 480x320 --view top --threads 2 --script '" + script + "'",
                             &out);
    ASSERT_EQ(rc, 0) << out;
    const std::string last = script_line(out, 4);
    ASSERT_FALSE(last.empty()) << out;
    if (diverge) {
      EXPECT_NE(last.find("diverged: particle"), std::string::npos) << last;
      EXPECT_NE(last.find("above run.speed_limit"), std::string::npos) << last;
      EXPECT_NE(last.find("paused"), std::string::npos) << last;
      // Stopped where it diverged: `icedem run` checks at each output row (every 0.02 s) and
      // stops at 0.100 s; the window checks after each few steps, so a little before.
      EXPECT_GT(number_after(last, "t = "), 0.06) << last;
      EXPECT_LE(number_after(last, "t = "), 0.1001) << last;
    } else {
      EXPECT_EQ(last.find("diverged"), std::string::npos) << last;
      EXPECT_GT(number_after(last, "t = "), 0.09)
          << "the control run gets past that time: " << last;
    }
    test::Image im;
    ASSERT_TRUE(read_png(shot.string(), &im.w, &im.h, &im.px)) << out;
    red[diverge] = banner_pixels(im);
    fs::remove(shot);
  }
  EXPECT_GT(red[1], 5000) << "no banner";
  EXPECT_LT(red[0], 500) << "the control run has the banner's red already";
}

// The camera follows the ship when the cover moves with it (window.enabled), as `icedem render`
// does: between two paused moments the top view's target moves along x by the ship's travel,
// v (t2 - t1) for the prescribed 3 m/s, and without the window it stays. "advance S" runs S
// simulated seconds and waits for them, so each paused line's snapshot is the status's time.
// Tolerance: the log's 5 decimals of the target and 6 of the time, 1e-4 m.
TEST(Gui, CameraFollowsTheShipWhenTheCoverMovesWithIt) {
  std::string out;
  if (test::run("command -v xvfb-run", &out) != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path gui = fs::path(ICEDEM_BINARY).parent_path() / "gui" / "icedem-gui";
  if (!fs::exists(gui)) GTEST_SKIP() << gui << " is not built";
  const std::string scene = std::string(ICEDEM_SOURCE_DIR) +
                            "/tests/scenes/tiny-ship.toml --set ice.length=6"
                            " --set ice.particle_diameter=0.4 --set ship.speed=3"
                            " --set window.ahead=7 --set window.astern=1 --set window.strip=1";
  for (const bool window : {true, false}) {
    SCOPED_TRACE(window ? "window" : "no window");
    const std::string script = "pause; advance 0.2; wait 3; advance 1; wait 3";
    const int rc = test::run(kXvfb + gui.string() + " " + scene +
                                 " --set window.enabled=" + (window ? "true" : "false") +
                                 " --size 320x240 --view top --threads 1 --script '" + script + "'",
                             &out);
    ASSERT_EQ(rc, 0) << out;
    const std::string a = script_line(out, 3), b = script_line(out, 5);
    ASSERT_FALSE(a.empty() || b.empty()) << out;
    const double t1 = number_after(a, "t = "), t2 = number_after(b, "t = ");
    const double x1 = number_after(a, "target ("), x2 = number_after(b, "target (");
    ASSERT_GT(t2 - t1, 0.5) << a << "\n" << b;
    EXPECT_NEAR(x2 - x1, window ? 3 * (t2 - t1) : 0.0, 1e-4) << a << "\n" << b;
  }
}

}  // namespace
}  // namespace icedem::render
