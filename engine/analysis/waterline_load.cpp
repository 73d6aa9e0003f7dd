#include "analysis/waterline_load.h"

#include <cmath>

namespace icedem::analysis {

WaterlineLoad waterline_load(const std::vector<HullTriangleLoad>& tris, double draft_m,
                             double ice_thickness_m, double bin_m) {
  WaterlineLoad w;
  double stem = -INFINITY;
  for (const auto& t : tris)
    if (std::abs(t.z - draft_m) <= ice_thickness_m) stem = std::max(stem, t.x);
  if (!(stem > 0) || !(bin_m > 0)) return w;
  w.stem_x = stem;
  w.bin = bin_m;
  const int nb = static_cast<int>(std::ceil(stem / bin_m));
  w.port.assign(static_cast<size_t>(nb), 0.0);
  w.starboard.assign(static_cast<size_t>(nb), 0.0);
  for (int b = 0; b < nb; ++b) w.aft.push_back((b + 0.5) * bin_m);
  for (const auto& t : tris) {
    if (t.z < draft_m - 2 * ice_thickness_m || t.z > draft_m + ice_thickness_m ||
        !(t.mean_pressure > 0))
      continue;
    const int b = static_cast<int>((stem - t.x) / bin_m);
    if (b < 0 || b >= nb) continue;
    (t.y >= 0 ? w.port : w.starboard)[static_cast<size_t>(b)] += t.mean_pressure * t.area / bin_m;
  }
  return w;
}

}  // namespace icedem::analysis
