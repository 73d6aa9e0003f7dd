// Ice load along the water line: the mean normal load per metre of hull length, port and
// starboard, from the stem aft, out of the per-triangle statistics of hull_loads.csv.
#pragma once
#include <vector>

namespace icedem::analysis {

struct HullTriangleLoad {
  double x, y, z;        // m, centroid in the ship frame (keel at z = 0, y to port)
  double area;           // m^2
  double mean_pressure;  // Pa, normal pressure averaged over the steady stage
};

struct WaterlineLoad {
  double stem_x = 0;        // m, most forward centroid within the ice thickness of the water line
  double bin = 0;           // m, bin length along x
  std::vector<double> aft;  // m, bin centres as distance aft of the stem
  std::vector<double> port,
      starboard;  // N/m, sum of mean pressure x area in the bin over its length
};

// Triangles whose centroid lies from 2 h below to h above the water line z = draft (the ice
// cover's thickness and the broken ice pushed under it) are summed in bins of `bin_m` from
// the stem to midships (x = 0). Empty when no triangle lies in that band ahead of midships.
WaterlineLoad waterline_load(const std::vector<HullTriangleLoad>& tris, double draft_m,
                             double ice_thickness_m, double bin_m);

}  // namespace icedem::analysis
