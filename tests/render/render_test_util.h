// Helpers shared by the render tests: images, projection of world points, processes.
#pragma once
#include <sys/wait.h>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "render/camera.h"

namespace icedem::render::test {

struct Image {
  int w = 0, h = 0;
  std::vector<uint8_t> px;  // RGBA, top-down
  std::array<int, 3> at(int x, int y) const {
    const size_t i = (size_t(y) * size_t(w) + size_t(x)) * 4;
    return {px[i], px[i + 1], px[i + 2]};
  }
};

// Pixel (top-left origin) where a world point lands, or false if behind the camera.
inline bool project(const Camera& cam, int w, int h, const Vec3& p, int* px, int* py) {
  const Mat4 v = cam.view_matrix();
  const Mat4 pr = cam.projection(double(w) / h, 100.0);
  const double in[4] = {p.x, p.y, p.z, 1};
  double e[4] = {0, 0, 0, 0}, c[4] = {0, 0, 0, 0};
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) e[r] += double(v[size_t(k * 4 + r)]) * in[k];
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) c[r] += double(pr[size_t(k * 4 + r)]) * e[k];
  if (c[3] <= 0) return false;
  *px = int(std::floor((c[0] / c[3] * 0.5 + 0.5) * w));
  *py = int(std::floor((0.5 - c[1] / c[3] * 0.5) * h));
  return *px >= 0 && *py >= 0 && *px < w && *py < h;
}

// Number of distinct colours (quantised to 4 bits a channel): 1 means a blank image.
inline int distinct_colours(const Image& im) {
  std::vector<bool> seen(4096, false);
  int n = 0;
  for (size_t i = 0; i + 3 < im.px.size(); i += 4) {
    const int k = (im.px[i] >> 4) << 8 | (im.px[i + 1] >> 4) << 4 | (im.px[i + 2] >> 4);
    if (!seen[size_t(k)]) seen[size_t(k)] = true, ++n;
  }
  return n;
}

// Runs a shell command; returns its exit code and its stdout+stderr in *out.
inline int run(const std::string& cmd, std::string* out) {
  out->clear();
  FILE* f = popen((cmd + " 2>&1").c_str(), "r");
  if (!f) return -1;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) out->append(buf, n);
  const int status = pclose(f);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace icedem::render::test
