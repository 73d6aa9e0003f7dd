// Times one off-screen frame of a large synthetic ice sheet (llvmpipe through OSMesa):
// upload, draw and read-back, median over several frames after a warm-up.
//   icedem_render_bench [--n 100000] [--size 1280x720] [--frames 9] [--view overview]
//                       [--msaa] [--bonds none|damaged|all] [--no-overlay] [--out frame.png]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "render/offscreen.h"
#include "render/overlay.h"
#include "render/synthetic.h"

using namespace icedem;
using namespace icedem::render;

int main(int argc, char** argv) {
  int n = 100000, w = 1280, h = 720, frames = 9;
  std::string view_name = "overview", out;
  bool msaa = false, overlay = true;
  BondMode bonds = BondMode::kDamaged;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--n")
      n = std::stoi(next());
    else if (a == "--size")
      std::sscanf(next().c_str(), "%dx%d", &w, &h);
    else if (a == "--frames")
      frames = std::stoi(next());
    else if (a == "--view")
      view_name = next();
    else if (a == "--out")
      out = next();
    else if (a == "--msaa")
      msaa = true;
    else if (a == "--no-overlay")
      overlay = false;
    else if (a == "--bonds") {
      const std::string b = next();
      bonds = b == "none" ? BondMode::kNone : b == "all" ? BondMode::kAll : BondMode::kDamaged;
    } else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  // Two layers of a sheet three times as long as wide: n spheres in all.
  const int ny = std::max(1, int(std::sqrt(n / 2.0 / 3.0)));
  const int nx = std::max(1, n / 2 / ny);
  SyntheticScene scene = make_synthetic(nx, ny, 2, 0.15, 0.3 * 2 * 0.15 * nx, true);
  const StateView v = scene.view();
  std::string err;
  auto canvas = OffscreenCanvas::create(w, h, &err);
  if (!canvas) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  Camera cam;
  named_view(view_name, scene_bounds(v), double(w) / h, &cam);
  RenderOptions opt;
  opt.msaa = msaa;
  opt.bonds = bonds;
  std::vector<double> ms;
  std::vector<uint8_t> rgba;
  for (int f = 0; f < frames + 1; ++f) {  // frame 0 is the warm-up (shader compile)
    const auto t0 = std::chrono::steady_clock::now();
    canvas->begin();
    const FrameInfo info = canvas->draw_scene(v, cam, opt);
    FrameCaption cap;
    cap.title = "render bench";
    cap.time = v.time;
    cap.view = view_name;
    if (overlay) draw_frame_overlay(canvas->overlay(), w, h, cap, info, opt.field);
    canvas->end(&rgba);
    const auto t1 = std::chrono::steady_clock::now();
    if (f > 0) ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf(
      "%d spheres, %d bonds, %dx%d, view %s, msaa %s: median %.1f ms (min %.1f, max %.1f) over %d "
      "frames\n",
      v.n_particles, v.n_bonds, w, h, view_name.c_str(), msaa ? "4x" : "off", ms[ms.size() / 2],
      ms.front(), ms.back(), frames);
  if (!out.empty()) {
    canvas->begin();
    const FrameInfo info = canvas->draw_scene(v, cam, opt);
    FrameCaption cap;
    cap.title = "render bench";
    cap.time = v.time;
    cap.view = view_name;
    draw_frame_overlay(canvas->overlay(), w, h, cap, info, opt.field);
    if (!canvas->end_png(out, &err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 1;
    }
  }
  return 0;
}
