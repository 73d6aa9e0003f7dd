// Line plots drawn with ImGui's ImDrawList (ImPlot is not packaged on Debian): axes,
// ticks, labels, legend, several series, running means, vertical markers, log axes.
// Used live in the window and off-screen to write PNGs (sweep.png, study.png, ...).
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

struct ImDrawList;

namespace icedem::render {

struct PlotSeries {
  std::string name;          // legend entry; empty = not in the legend
  std::vector<double> x, y;  // same length; non-finite points break the line
  uint32_t color = 0;        // IM_COL32 (ABGR); 0 = next of the default palette
  float thickness = 1.5f;    // px
  bool points = false;       // draw a dot at every point (for sparse data)
  bool line = true;          // join the points
  double running_mean = 0;   // > 0: also draw the trailing mean over this x window,
                             // bold, with the raw series faint
};

struct PlotMarker {
  double x = 0;        // where the vertical line goes
  std::string label;   // written at the top of the line
  uint32_t color = 0;  // 0 = grey
};

struct PlotSpec {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotMarker> markers;
  bool log_x = false, log_y = false;  // log axes ignore points <= 0
  // Axis limits; NaN = from the data.
  double x_min = std::numeric_limits<double>::quiet_NaN();
  double x_max = std::numeric_limits<double>::quiet_NaN();
  double y_min = std::numeric_limits<double>::quiet_NaN();
  double y_max = std::numeric_limits<double>::quiet_NaN();
  bool y_include_zero = false;  // stretch the linear y range to contain 0
  bool legend = true;
  bool grid = true;
  bool dark = false;        // light text on a dark panel (window overlays)
  float font_scale = 1.0f;  // text size relative to the current ImGui font
};

// Trailing mean of y over the x window [x_i - window, x_i] (x ascending).
std::vector<double> running_mean(const std::vector<double>& x, const std::vector<double>& y,
                                 double window);

// "Nice" tick positions (1, 2, 5 x 10^k) covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target);
// Ticks of a log axis over [lo, hi] (lo > 0): the decades, with 2 and 5 x 10^k labelled too
// when under two decades show, the other multiples as minor ticks; a range with fewer than two
// of those gets the linear axis's nice ticks inside it, so every axis shows numbers.
void log_ticks(double lo, double hi, int target, std::vector<double>* major,
               std::vector<double>* minor);
// Tick label: short, without trailing zeros ("0.25", "1e+06").
std::string tick_label(double v, double step);

// Draws the plot into the rectangle [x0, y0]-[x1, y1] (pixels) of a draw list.
void draw_plot(ImDrawList* dl, float x0, float y0, float x1, float y1, const PlotSpec& spec);

// Renders the plot off-screen (OSMesa, no display) to a w x h PNG. False and *error if
// the size is out of range, the context cannot be made or the file cannot be written.
bool render_plot_png(const PlotSpec& spec, const std::string& path, int w, int h,
                     std::string* error);

}  // namespace icedem::render
