#include "ship/hydrostatics.h"

#include <algorithm>
#include <string>

namespace icedem {
namespace {

// Sums over the clipped triangles (world frame, relative to a point p0 on the plane).
struct Sums {
  double vol6 = 0;  // 6 x volume
  Vec3 vol_moment;  // 24 x volume-weighted centre, relative to p0
  // Of the triangles' signed projected areas a_z = A n_z (the cap's are minus these):
  double az = 0, az_x = 0, az_y = 0, az_xx = 0, az_yy = 0;
  double wetted = 0;
  void add(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n2 = cross(b - a, c - a);  // twice the area vector
    const double v6 = dot(a, cross(b, c));
    vol6 += v6;
    vol_moment += (a + b + c) * v6;
    const double az2 = n2.z;  // 2 A n_z
    az += az2;
    az_x += az2 * (a.x + b.x + c.x);  // x 6: mean x is the sum / 3, and A = |n2| / 2
    az_y += az2 * (a.y + b.y + c.y);
    // int_T x^2 dA = A / 6 (x_a^2 + x_b^2 + x_c^2 + x_a x_b + x_b x_c + x_c x_a)
    az_xx += az2 * (a.x * a.x + b.x * b.x + c.x * c.x + a.x * b.x + b.x * c.x + c.x * a.x);
    az_yy += az2 * (a.y * a.y + b.y * b.y + c.y * c.y + a.y * b.y + b.y * c.y + c.y * a.y);
    wetted += norm(n2);
  }
};

}  // namespace

Submerged submerged(const TriMesh& mesh, const Mat3& rot, const Vec3& origin, double level) {
  std::vector<Vec3> scratch;
  return submerged(mesh, rot, origin, level, scratch);
}

Submerged submerged(const TriMesh& mesh, const Mat3& rot, const Vec3& origin, double level,
                    std::vector<Vec3>& world) {
  const Vec3 p0{origin.x, origin.y, level};
  if (world.size() != mesh.vertices.size()) world.resize(mesh.vertices.size());
  for (size_t k = 0; k < world.size(); ++k) world[k] = origin + rot * mesh.vertices[k] - p0;
  Sums s;
  for (const auto& t : mesh.tris) {
    Vec3 v[3];
    double d[3];
    int below = 0;
    for (int k = 0; k < 3; ++k) {
      v[k] = world[t[k]];
      d[k] = v[k].z;  // height above the plane
      below += d[k] < 0;
    }
    if (below == 0) continue;
    if (below == 3) {
      s.add(v[0], v[1], v[2]);
      continue;
    }
    // Sutherland-Hodgman against the plane: the part with z <= 0, in the triangle's order
    // (so its normal still points out), three or four corners.
    Vec3 poly[4];
    int m = 0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 &p = v[k], &q = v[(k + 1) % 3];
      const double dp = d[k], dq = d[(k + 1) % 3];
      if (dp <= 0) poly[m++] = p;
      if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) {
        const double f = dp / (dp - dq);
        Vec3 x = p + (q - p) * f;
        x.z = 0;
        poly[m++] = x;
      }
    }
    for (int k = 1; k + 1 < m; ++k) s.add(poly[0], poly[k], poly[k + 1]);
  }
  Submerged out;
  out.volume = s.vol6 / 6;
  out.centre = out.volume > 0 ? p0 + s.vol_moment / (4 * s.vol6) : origin;
  // The cap: minus the triangles' projected sums; the factors undo those in Sums::add.
  out.area = -s.az / 2;
  out.wetted_area = s.wetted / 2;
  if (out.area > 0) {
    const double sx = -s.az_x / 6, sy = -s.az_y / 6;  // int x dA, int y dA (relative to p0)
    const double xc = sx / out.area, yc = sy / out.area;
    out.inertia_yy = -s.az_xx / 12 - out.area * xc * xc;
    out.inertia_xx = -s.az_yy / 12 - out.area * yc * yc;
  }
  return out;
}

double draft_for_volume(const TriMesh& mesh, double volume) {
  double zlo = mesh.vertices.empty() ? 0 : mesh.vertices[0].z, zhi = zlo;
  for (const Vec3& q : mesh.vertices) zlo = std::min(zlo, q.z), zhi = std::max(zhi, q.z);
  const Mat3 upright;
  const Vec3 origin{};
  const double whole = signed_volume(mesh);
  if (!(volume > 0) || whole < volume)
    throw MeshError("the hull cannot float: it displaces " + std::to_string(whole) +
                    " m^3 when wholly submerged, and " + std::to_string(volume) +
                    " m^3 (the ship's mass over the water's density) are needed");
  double a = zlo, b = zhi;
  while (b - a > 1e-9 * (zhi - zlo)) {
    const double z = 0.5 * (a + b);
    (submerged(mesh, upright, origin, z).volume < volume ? a : b) = z;
  }
  return 0.5 * (a + b);
}

}  // namespace icedem
