#include "analysis/hull_waterline.h"

#include <cmath>
#include <stdexcept>

#include "analysis/lindqvist.h"

namespace icedem::analysis {

WaterlineDimensions wedge_hull_waterline(double length_m, double beam_m, double depth_m,
                                         double draft_m, double stem_angle_deg,
                                         double entrance_angle_deg) {
  if (!(length_m > 0 && beam_m > 0 && depth_m > 0 && draft_m > 0 && draft_m <= depth_m))
    throw std::invalid_argument("wedge_hull_waterline: need positive sizes and draft <= depth");
  if (!(stem_angle_deg > 0 && stem_angle_deg < 90 && entrance_angle_deg > 0 &&
        entrance_angle_deg < 90))
    throw std::invalid_argument("wedge_hull_waterline: angles must lie in (0, 90) deg");
  WaterlineDimensions d;
  d.stem_rake_m = (depth_m - draft_m) / std::tan(deg_to_rad(stem_angle_deg));
  d.waterline_length_m = length_m - d.stem_rake_m;
  d.bow_length_m = 0.5 * beam_m / std::tan(deg_to_rad(entrance_angle_deg));
  d.parallel_midbody_m = d.waterline_length_m - d.bow_length_m;
  if (!(d.parallel_midbody_m > 0))
    throw std::invalid_argument("wedge_hull_waterline: the bow is longer than the waterline");
  return d;
}

}  // namespace icedem::analysis
