#include "render/plot.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/offscreen.h"

namespace icedem::render {

std::vector<double> running_mean(const std::vector<double>& x, const std::vector<double>& y,
                                 double window) {
  const size_t n = std::min(x.size(), y.size());
  std::vector<double> out(n, std::nan(""));
  double sum = 0;
  size_t count = 0, lo = 0;
  for (size_t i = 0; i < n; ++i) {
    if (std::isfinite(y[i])) sum += y[i], ++count;
    while (lo < i && x[lo] < x[i] - window) {
      if (std::isfinite(y[lo])) sum -= y[lo], --count;
      ++lo;
    }
    if (count > 0) out[i] = sum / double(count);
  }
  return out;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> t;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  const double step = (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * mag;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
    t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return t;
}

std::string tick_label(double v, double step) {
  char buf[64];
  const double a = std::abs(v);
  if (v != 0 && (a >= 1e5 || a < 1e-3)) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
  } else {
    int dec = step > 0 ? std::max(0, int(-std::floor(std::log10(step) + 1e-9))) : 2;
    dec = std::min(dec, 6);
    std::snprintf(buf, sizeof buf, "%.*f", dec, v);
  }
  return buf;
}

namespace {

const ImU32 kPalette[] = {IM_COL32(31, 119, 180, 255),  IM_COL32(255, 127, 14, 255),
                          IM_COL32(44, 160, 44, 255),   IM_COL32(214, 39, 40, 255),
                          IM_COL32(148, 103, 189, 255), IM_COL32(140, 86, 75, 255),
                          IM_COL32(227, 119, 194, 255), IM_COL32(127, 127, 127, 255),
                          IM_COL32(188, 189, 34, 255),  IM_COL32(23, 190, 207, 255)};

ImU32 with_alpha(ImU32 c, float a) {
  const unsigned int al = static_cast<unsigned int>(std::lround(a * 255.0f));
  return (c & 0x00FFFFFFu) | (al << 24);
}

// One axis: data range to pixels, linear or log10.
struct Axis {
  double lo = 0, hi = 1;
  bool log = false;
  float p0 = 0, p1 = 1;  // pixel positions of lo and hi
  double tr(double v) const { return log ? std::log10(v) : v; }
  bool valid(double v) const { return std::isfinite(v) && (!log || v > 0); }
  float px(double v) const {
    const double a = tr(lo), b = tr(hi);
    return p0 + float((tr(v) - a) / (b - a)) * (p1 - p0);
  }
};

void range_of(const PlotSpec& s, bool y, bool log, double* lo, double* hi) {
  *lo = INFINITY, *hi = -INFINITY;
  for (const auto& se : s.series) {
    const auto& v = y ? se.y : se.x;
    for (double d : v)
      if (std::isfinite(d) && (!log || d > 0)) *lo = std::min(*lo, d), *hi = std::max(*hi, d);
  }
  if (!y)
    for (const auto& m : s.markers)
      if (std::isfinite(m.x) && (!log || m.x > 0))
        *lo = std::min(*lo, m.x), *hi = std::max(*hi, m.x);
}

void finish_range(double* lo, double* hi, bool log, bool pad, bool include_zero) {
  if (!(*lo <= *hi)) *lo = log ? 1 : 0, *hi = log ? 10 : 1;
  if (!log && include_zero) *lo = std::min(*lo, 0.0), *hi = std::max(*hi, 0.0);
  if (log) {
    if (*hi <= *lo) *lo /= 2, *hi *= 2;
    if (pad) {
      const double f = std::pow(*hi / *lo, 0.04);
      *lo /= f, *hi *= f;
    }
    return;
  }
  if (*hi <= *lo) {
    if (include_zero && *lo == 0) {
      *hi = 1;  // all zero: show 0..1 rather than a range below zero
    } else {
      const double d = std::abs(*lo) > 0 ? 0.1 * std::abs(*lo) : 1.0;
      *lo -= d, *hi += d;
    }
  }
  if (pad) {
    const double d = 0.05 * (*hi - *lo);
    if (!(include_zero && *lo == 0)) *lo -= d;
    *hi += d;
  }
}

// Major ticks, and minor ones for log axes (log_ticks).
void ticks_for(const Axis& a, int target, std::vector<double>* major, std::vector<double>* minor) {
  if (a.log) return log_ticks(a.lo, a.hi, target, major, minor);
  minor->clear();
  *major = nice_ticks(a.lo, a.hi, target);
}

std::string log_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Draws a series as polylines, broken at invalid points, thinned to min/max per pixel
// column when there are many more points than pixels.
void draw_line(ImDrawList* dl, const Axis& ax, const Axis& ay, const std::vector<double>& x,
               const std::vector<double>& y, ImU32 col, float th) {
  const size_t n = std::min(x.size(), y.size());
  std::vector<ImVec2> pts;
  pts.reserve(std::min<size_t>(n, 8192));
  const bool thin = double(n) > 6.0 * std::abs(ax.p1 - ax.p0);
  int col_px = INT32_MIN;
  float cmin = 0, cmax = 0, clast = 0, cx = 0;
  auto flush_col = [&]() {
    if (col_px == INT32_MIN) return;
    pts.push_back(ImVec2(cx, cmin));
    if (cmax != cmin) pts.push_back(ImVec2(cx, cmax));
    if (clast != cmax) pts.push_back(ImVec2(cx, clast));
  };
  auto flush = [&]() {
    if (thin) flush_col(), col_px = INT32_MIN;
    if (pts.size() >= 2) dl->AddPolyline(pts.data(), int(pts.size()), col, 0, th);
    pts.clear();
  };
  for (size_t i = 0; i < n; ++i) {
    if (!ax.valid(x[i]) || !ay.valid(y[i])) {
      flush();
      continue;
    }
    const float px = ax.px(x[i]), py = ay.px(y[i]);
    if (!thin) {
      pts.push_back(ImVec2(px, py));
      continue;
    }
    const int c = int(std::floor(px));
    if (c != col_px) {
      flush_col();
      col_px = c, cx = px, cmin = cmax = clast = py;
    } else {
      cmin = std::min(cmin, py), cmax = std::max(cmax, py), clast = py;
    }
  }
  flush();
}

}  // namespace

void draw_plot(ImDrawList* dl, float x0, float y0, float x1, float y1, const PlotSpec& spec) {
  ImFont* font = ImGui::GetFont();
  const float fs = ImGui::GetFontSize() * spec.font_scale;
  auto text_size = [&](const std::string& s) {
    return font->CalcTextSizeA(fs, 1e9f, 0.0f, s.c_str());
  };
  auto text = [&](float x, float y, ImU32 c, const std::string& s) {
    dl->AddText(font, fs, ImVec2(x, y), c, s.c_str());
  };
  const ImU32 c_text = spec.dark ? IM_COL32(230, 230, 230, 255) : IM_COL32(25, 25, 25, 255);
  const ImU32 c_grid = spec.dark ? IM_COL32(255, 255, 255, 40) : IM_COL32(0, 0, 0, 30);
  const ImU32 c_axis = spec.dark ? IM_COL32(200, 200, 200, 255) : IM_COL32(40, 40, 40, 255);

  // Data ranges (running means stay inside the raw range, so the raw data decides).
  Axis ax, ay;
  ax.log = spec.log_x, ay.log = spec.log_y;
  double lo, hi;
  range_of(spec, false, ax.log, &lo, &hi);
  if (std::isfinite(spec.x_min)) lo = spec.x_min;
  if (std::isfinite(spec.x_max)) hi = spec.x_max;
  // Time axes end at the data; log axes and scatter points get a margin so the end points
  // are not cut in half.
  bool any_points = false;
  for (const auto& se : spec.series) any_points = any_points || se.points;
  const bool fixed_x = std::isfinite(spec.x_min) && std::isfinite(spec.x_max);
  finish_range(&lo, &hi, ax.log, !fixed_x && (ax.log || any_points), false);
  ax.lo = lo, ax.hi = hi;
  range_of(spec, true, ay.log, &lo, &hi);
  const bool fixed_y = std::isfinite(spec.y_min) && std::isfinite(spec.y_max);
  if (std::isfinite(spec.y_min)) lo = spec.y_min;
  if (std::isfinite(spec.y_max)) hi = spec.y_max;
  finish_range(&lo, &hi, ay.log, !fixed_y, spec.y_include_zero);
  ay.lo = lo, ay.hi = hi;

  // Layout: title and y label on top, tick labels left and below, x label at the bottom.
  std::vector<double> ymaj, ymin_t, xmaj, xmin_t;
  std::vector<std::string> ylab;
  const float h_px = y1 - y0, w_px = x1 - x0;
  const float mt =
      (spec.title.empty() ? 0.6f : 1.6f) * fs + (spec.y_label.empty() ? 0 : 1.2f * fs) + 4;
  const float mb = 1.4f * fs + (spec.x_label.empty() ? 0 : 1.3f * fs) + 4;
  const float mr = 0.9f * fs;
  float px0 = 0, px1 = 0, py0 = 0, py1 = 0;
  double xstep = 1;
  // The ticks and the plot area for the current ranges (the y labels' width sets the left
  // margin); false when the area is too small to draw in.
  auto layout = [&]() {
    ay.p0 = 0, ay.p1 = 1;
    ticks_for(ay, std::max(2, int(h_px / (3.2f * fs))), &ymaj, &ymin_t);
    const double ystep = ymaj.size() > 1 ? ymaj[1] - ymaj[0] : ay.hi - ay.lo;
    float ml = 0;
    ylab.clear();
    for (double t : ymaj) {
      ylab.push_back(ay.log ? log_label(t) : tick_label(t, ystep));
      ml = std::max(ml, text_size(ylab.back()).x);
    }
    ml += 0.8f * fs + 6;
    px0 = x0 + ml, px1 = x1 - mr, py0 = y0 + mt, py1 = y1 - mb;
    if (px1 - px0 < 20 || py1 - py0 < 20) return false;
    ax.p0 = px0, ax.p1 = px1;
    ay.p0 = py1, ay.p1 = py0;
    ticks_for(ax, std::max(2, int(w_px / (6.0f * fs))), &xmaj, &xmin_t);
    xstep = xmaj.size() > 1 ? xmaj[1] - xmaj[0] : ax.hi - ax.lo;
    return true;
  };
  if (!layout()) return;

  // Legend entries, one per named series.
  struct Entry {
    std::string name;
    ImU32 color;
    float th;
    bool points;
  };
  std::vector<Entry> legend;
  for (size_t k = 0; k < spec.series.size(); ++k) {
    const PlotSeries& s = spec.series[k];
    if (s.name.empty()) continue;
    std::string name = s.name;
    if (s.running_mean > 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " (mean over %g)", s.running_mean);
      name += buf;
    }
    legend.push_back({name, s.color ? s.color : kPalette[k % 10],
                      s.thickness + (s.running_mean > 0 ? 1.0f : 0.0f), s.points && !s.line});
  }
  // Legend inside the plot area, in the corner that hides the fewest data points (the
  // points and the midpoints of the lines between them, as a share of each series); top right
  // when it is a tie. A series drawn with dots (sparse, measured data) weighs ten times a
  // line, so the box covers a reference curve before it covers data. When every corner hides
  // some data and the y range is the data's own (linear), the range grows upwards until the
  // top corners are clear, as long as that leaves the data at least half the height.
  const float sw = 1.6f * fs, lh = 1.15f * fs;
  float w_box = 0, h_box = 0, bx0 = 0, by0 = 0;
  auto place_legend = [&]() {
    // A name too long for the plot area is cut short with "..." so the box stays inside it.
    const float max_text = std::max(fs, (px1 - px0) - 12 - sw - 14);
    for (auto& e : legend)
      if (text_size(e.name).x > max_text) {
        while (!e.name.empty() && text_size(e.name + "...").x > max_text) e.name.pop_back();
        e.name += "...";
      }
    float lw = 0;
    for (const auto& e : legend) lw = std::max(lw, text_size(e.name).x);
    w_box = lw + sw + 14, h_box = lh * float(legend.size()) + 6;
    auto hidden = [&](float lx, float ly0) {
      double n = 0;
      auto in = [&](float x, float y) {
        return x >= lx && x <= lx + w_box && y >= ly0 && y <= ly0 + h_box;
      };
      for (const PlotSeries& sr : spec.series) {
        const size_t m = std::min(sr.x.size(), sr.y.size());
        int covered = 0;
        for (size_t i = 0; i < m; ++i) {
          if (!ax.valid(sr.x[i]) || !ay.valid(sr.y[i])) continue;
          const float x = ax.px(sr.x[i]), y = ay.px(sr.y[i]);
          covered += in(x, y);
          if (i + 1 < m && ax.valid(sr.x[i + 1]) && ay.valid(sr.y[i + 1]))
            covered += in(0.5f * (x + ax.px(sr.x[i + 1])), 0.5f * (y + ay.px(sr.y[i + 1])));
        }
        // The share of the series hidden, so a dense curve weighs as one series.
        if (m > 0) n += (sr.points ? 10.0 : 1.0) * covered / (2.0 * static_cast<double>(m));
      }
      return n;
    };
    const float corners[4][2] = {{px1 - 6 - w_box, py0 + 6},
                                 {px0 + 6, py0 + 6},
                                 {px1 - 6 - w_box, py1 - 6 - h_box},
                                 {px0 + 6, py1 - 6 - h_box}};
    int best = 0;
    double best_n = hidden(corners[0][0], corners[0][1]);
    for (int c = 1; c < 4; ++c) {
      const double n = hidden(corners[c][0], corners[c][1]);
      if (n < best_n - 1e-9) best = c, best_n = n;
    }
    bx0 = corners[best][0], by0 = corners[best][1];
    return best_n;
  };
  if (spec.legend && !legend.empty() && place_legend() > 0 && !ay.log &&
      !std::isfinite(spec.y_max)) {
    double top = -INFINITY;  // the highest data point
    for (const auto& se : spec.series)
      for (double v : se.y)
        if (std::isfinite(v)) top = std::max(top, v);
    // The data below the box: (hi - top) / (hi - lo) >= f, f the box's share of the height.
    const double f = double(h_box + 14) / double(py1 - py0);
    if (std::isfinite(top) && f < 0.5) {
      const double hi0 = ay.hi;
      ay.hi = std::max(ay.hi, (top - f * ay.lo) / (1 - f));
      if (!layout()) return;
      if (place_legend() > 0) {  // no better (the margin changed the ticks): as it was
        ay.hi = hi0;
        if (!layout()) return;
        place_legend();
      }
    }
  }

  if (!spec.title.empty()) {
    const ImVec2 ts = text_size(spec.title);
    text(0.5f * (x0 + x1 - ts.x), y0 + 0.3f * fs, c_text, spec.title);
  }
  if (!spec.y_label.empty()) text(x0 + 4, py0 - 1.25f * fs - 2, c_text, spec.y_label);
  if (!spec.x_label.empty()) {
    const ImVec2 ts = text_size(spec.x_label);
    text(0.5f * (px0 + px1 - ts.x), y1 - 1.25f * fs - 2, c_text, spec.x_label);
  }

  // Grid and ticks.
  for (size_t i = 0; i < ymaj.size(); ++i) {
    const float py = ay.px(ymaj[i]);
    if (py < py0 - 0.5f || py > py1 + 0.5f) continue;
    if (spec.grid) dl->AddLine(ImVec2(px0, py), ImVec2(px1, py), c_grid);
    dl->AddLine(ImVec2(px0 - 4, py), ImVec2(px0, py), c_axis);
    const ImVec2 ts = text_size(ylab[i]);
    text(px0 - 6 - ts.x, py - 0.5f * ts.y, c_text, ylab[i]);
  }
  for (double t : ymin_t) {
    const float py = ay.px(t);
    dl->AddLine(ImVec2(px0 - 2, py), ImVec2(px0, py), c_axis);
  }
  for (double t : xmaj) {
    const float px = ax.px(t);
    if (px < px0 - 0.5f || px > px1 + 0.5f) continue;
    if (spec.grid) dl->AddLine(ImVec2(px, py0), ImVec2(px, py1), c_grid);
    dl->AddLine(ImVec2(px, py1), ImVec2(px, py1 + 4), c_axis);
    const std::string s = ax.log ? log_label(t) : tick_label(t, xstep);
    const ImVec2 ts = text_size(s);
    text(px - 0.5f * ts.x, py1 + 5, c_text, s);
  }
  for (double t : xmin_t) {
    const float px = ax.px(t);
    dl->AddLine(ImVec2(px, py1), ImVec2(px, py1 + 2), c_axis);
  }
  // y = 0 line when it is inside a linear range.
  if (!ay.log && ay.lo < 0 && ay.hi > 0)
    dl->AddLine(ImVec2(px0, ay.px(0)), ImVec2(px1, ay.px(0)), with_alpha(c_axis, 0.5f));

  // Series, clipped to the plot area.
  dl->PushClipRect(ImVec2(px0, py0), ImVec2(px1 + 1, py1 + 1), true);
  for (size_t k = 0; k < spec.series.size(); ++k) {
    const PlotSeries& s = spec.series[k];
    const ImU32 col = s.color ? s.color : kPalette[k % 10];
    if (s.running_mean > 0) {
      if (s.line)
        draw_line(dl, ax, ay, s.x, s.y, with_alpha(col, 0.30f), std::max(1.0f, 0.7f * s.thickness));
      const auto m = running_mean(s.x, s.y, s.running_mean);
      draw_line(dl, ax, ay, s.x, m, col, s.thickness + 1.0f);
    } else if (s.line) {
      draw_line(dl, ax, ay, s.x, s.y, col, s.thickness);
    }
    if (s.points) {
      const size_t n = std::min(s.x.size(), s.y.size());
      for (size_t i = 0; i < n; ++i)
        if (ax.valid(s.x[i]) && ay.valid(s.y[i]))
          dl->AddCircleFilled(ImVec2(ax.px(s.x[i]), ay.px(s.y[i])), 2.0f + s.thickness, col, 12);
    }
  }
  // Stage markers: dashed vertical lines, labels staggered so neighbours do not overlap.
  for (size_t k = 0; k < spec.markers.size(); ++k) {
    const PlotMarker& m = spec.markers[k];
    if (!ax.valid(m.x)) continue;
    const float px = ax.px(m.x);
    const ImU32 col = m.color ? m.color : with_alpha(c_axis, 0.7f);
    for (float y = py0; y < py1; y += 8)
      dl->AddLine(ImVec2(px, y), ImVec2(px, std::min(py1, y + 4)), col, 1.2f);
    if (!m.label.empty()) text(px + 3, py0 + 2 + float(k % 3) * 1.1f * fs, col, m.label);
  }
  dl->PopClipRect();
  dl->AddRect(ImVec2(px0, py0), ImVec2(px1, py1), c_axis);

  if (spec.legend && !legend.empty()) {
    const float bx1 = bx0 + w_box;
    const float by1 = by0 + h_box;
    dl->AddRectFilled(ImVec2(bx0, by0), ImVec2(bx1, by1),
                      spec.dark ? IM_COL32(20, 20, 25, 200) : IM_COL32(255, 255, 255, 215), 3);
    dl->AddRect(ImVec2(bx0, by0), ImVec2(bx1, by1), c_grid, 3);
    for (size_t i = 0; i < legend.size(); ++i) {
      const float ly = by0 + 3 + lh * float(i) + 0.5f * lh;
      if (legend[i].points)
        dl->AddCircleFilled(ImVec2(bx0 + 4 + 0.5f * sw, ly), 3.0f, legend[i].color);
      else
        dl->AddLine(ImVec2(bx0 + 4, ly), ImVec2(bx0 + 4 + sw, ly), legend[i].color, legend[i].th);
      text(bx0 + 10 + sw, ly - 0.5f * fs, c_text, legend[i].name);
    }
  }
}

bool render_plot_png(const PlotSpec& spec, const std::string& path, int w, int h,
                     std::string* error) {
  const float font_px = std::clamp(float(std::min(w, h)) / 28.0f, 13.0f, 28.0f);
  auto canvas = OffscreenCanvas::create(w, h, error, font_px);
  if (!canvas) return false;
  canvas->begin();
  canvas->clear(1, 1, 1);
  draw_plot(canvas->overlay(), 0, 0, float(w), float(h), spec);
  return canvas->end_png(path, error);
}

void log_ticks(double lo, double hi, int target, std::vector<double>* major,
               std::vector<double>* minor) {
  major->clear(), minor->clear();
  const int d0 = int(std::floor(std::log10(lo))), d1 = int(std::ceil(std::log10(hi)));
  const int every = std::max(1, (d1 - d0 + target - 1) / std::max(1, target));
  for (int d = d0; d <= d1; ++d) {
    const double base = std::pow(10.0, d);
    if (base >= lo * (1 - 1e-9) && base <= hi * (1 + 1e-9) && (d - d0) % every == 0)
      major->push_back(base);
    for (int k = 2; k <= 9; ++k) {
      const double v = k * base;
      if (v < lo || v > hi) continue;
      // With under two decades shown, label 2 and 5 too so the axis is readable.
      if (d1 - d0 <= 2 && (k == 2 || k == 5))
        major->push_back(v);
      else
        minor->push_back(v);
    }
  }
  std::sort(major->begin(), major->end());
  if (major->size() >= 2) return;
  // A range narrower than from one of 1, 2, 5 x 10^k to the next (21 s to 23 s, say): label
  // it as a linear axis would, so that it still shows its numbers.
  major->clear(), minor->clear();
  for (double t : nice_ticks(lo, hi, target))
    if (t > 0 && t >= lo * (1 - 1e-9) && t <= hi * (1 + 1e-9)) major->push_back(t);
}

}  // namespace icedem::render
