// ImGui-drawn overlays on the 3D view: colour bars, the frame caption, the help legend.
#pragma once
#include <string>
#include <vector>

#include "render/colormap.h"
#include "render/plot.h"
#include "render/renderer.h"

struct ImDrawList;

namespace icedem::render {

// Loads DejaVu Sans at `size_px` if present (else ImGui's default font) and sets a style
// for teaching screens. Call between ImGui::CreateContext and the first frame.
void setup_imgui(float size_px);

// A vertical colour bar at (x, y) of size (w, h) px with ticks and a title above it.
void draw_colorbar(ImDrawList* dl, float x, float y, float w, float h, Colormap map, double lo,
                   double hi, const std::string& title, bool dark = false);

// Everything written over an off-screen frame.
struct FrameCaption {
  std::string title;  // scene name
  double time = 0;    // s
  int bonds_broken = 0;
  int bonds_total = 0;
  std::string view;     // camera view name
  PlotSpec force_plot;  // resistance vs time so far; empty series = no plot
};

// Caption top-left, particle and pressure colour bars on the right, force plot bottom-left.
void draw_frame_overlay(ImDrawList* dl, int w, int h, const FrameCaption& cap,
                        const FrameInfo& info, ColorField field);

// A hull-only picture (the load map of `icedem report`): a title box top-left and the hull
// pressure colour bar (0 .. pressure_max, shown in kPa) on the right.
void draw_hull_map_overlay(ImDrawList* dl, int w, int h, const std::string& title,
                           const std::string& subtitle, double pressure_max_pa);

// The colour legend for teaching (what each colour means), as wrapped ImGui text lines.
std::vector<std::string> help_lines();

}  // namespace icedem::render
