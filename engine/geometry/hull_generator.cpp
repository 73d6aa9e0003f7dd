#include "geometry/hull_generator.h"

#include <cmath>
#include <string>

namespace icedem {

// The hull is the convex solid 0 <= z <= H, |y| <= B/2, x >= -L/2, cut by the two bow
// planes. Each horizontal section is a loop with the same number of points at every level
// (stem, port chain, transom, starboard chain), so the side surface is a grid of planar
// quads and the bottom and deck are grids between the port and starboard chains. The stern
// run, if any, then maps each vertex abaft its start: y scaled by the beam's taper, z moved so
// the bottom rises while the deck stays (an orientation-preserving map: the Jacobian is the
// product of the two positive factors, so the mesh stays closed and outward).
TriMesh generate_hull(const HullSpec& s) {
  const double deg = kPi / 180.0;
  const double tphi = std::tan(s.stem_angle_deg * deg),
               talpha = std::tan(s.entrance_angle_deg * deg);
  if (!(s.length > 0 && s.beam > 0 && s.depth > 0 && s.cell > 0))
    throw MeshError("hull: length, beam, depth and cell must be > 0");
  if (!(s.stem_angle_deg > 0 && s.stem_angle_deg < 90 && s.entrance_angle_deg > 0 &&
        s.entrance_angle_deg < 90))
    throw MeshError("hull: stem and entrance angles must lie in (0, 90) degrees");
  const double half = 0.5 * s.beam;
  auto x_stem = [&](double z) { return 0.5 * s.length - (s.depth - z) / tphi; };
  auto x_shoulder = [&](double z) { return x_stem(z) - half / talpha; };
  if (x_shoulder(0) <= -0.5 * s.length)
    throw MeshError(
        "hull: the bow (stem rake + entrance) is longer than the ship; raise the angles or the "
        "length");

  const double x_transom = -0.5 * s.length;
  const double x_run = x_transom + s.stern_run;  // where the aft body begins
  const double transom_half = s.transom_beam > 0 ? 0.5 * s.transom_beam : half;
  if (!(s.stern_run >= 0 && s.transom_beam >= 0 && s.transom_rise >= 0))
    throw MeshError("hull: stern run, transom beam and transom rise must be >= 0");
  if (s.stern_run > 0 && x_run >= x_shoulder(0))
    throw MeshError("hull: the stern run reaches into the bow; shorten it or lengthen the ship");
  if (transom_half > half) throw MeshError("hull: the transom beam is wider than the beam");
  if (s.transom_rise >= s.depth)
    throw MeshError("hull: the transom rise is not below the deck (depth H)");
  if (s.stern_run == 0 && (transom_half != half || s.transom_rise > 0))
    throw MeshError("hull: a transom beam or rise needs a stern run > 0");

  const int nz = std::max(1, static_cast<int>(std::ceil(s.depth / s.cell)));
  const int nb = std::max(
      1, static_cast<int>(std::ceil(half / std::sin(s.entrance_angle_deg * deg) / s.cell)));
  // Points from the shoulder to the stern run's start, and along the run (a column of
  // vertices at the run's start keeps its kink sharp).
  const int ns1 = std::max(1, static_cast<int>(std::ceil((x_shoulder(0) - x_run) / s.cell)));
  const int ns2 =
      s.stern_run > 0 ? std::max(1, static_cast<int>(std::ceil(s.stern_run / s.cell))) : 0;
  const int ns = ns1 + ns2;
  const int ny = std::max(2, static_cast<int>(std::ceil(s.beam / s.cell)));
  const int m = nb + ns;          // points along one side chain after the stem
  const int q_loop = 2 * m + ny;  // points per level

  // Port chain point i (0 = stem) at height z.
  auto port = [&](int i, double z) -> Vec3 {
    const Vec3 stem{x_stem(z), 0, z}, shoulder{x_shoulder(z), half, z}, run{x_run, half, z},
        stern{x_transom, half, z};
    if (i <= nb) return stem + (shoulder - stem) * (static_cast<double>(i) / nb);
    if (i <= nb + ns1) return shoulder + (run - shoulder) * (static_cast<double>(i - nb) / ns1);
    return run + (stern - run) * (static_cast<double>(i - nb - ns1) / ns2);
  };

  TriMesh mesh;
  for (int j = 0; j <= nz; ++j) {
    const double z = s.depth * j / nz;
    mesh.vertices.push_back(port(0, z));
    for (int i = 1; i <= m; ++i) mesh.vertices.push_back(port(i, z));
    for (int k = 1; k < ny; ++k)
      mesh.vertices.push_back({-0.5 * s.length, half * (1 - 2.0 * k / ny), z});
    for (int i = m; i >= 1; --i) {
      Vec3 p = port(i, z);
      mesh.vertices.push_back({p.x, -p.y, p.z});
    }
  }
  auto loop = [&](int j, int q) { return j * q_loop + ((q % q_loop) + q_loop) % q_loop; };
  // Side surface: quads between consecutive levels, outward for a counter-clockwise loop.
  for (int j = 0; j < nz; ++j)
    for (int q = 0; q < q_loop; ++q) {
      const int a0 = loop(j, q), b0 = loop(j, q + 1), a1 = loop(j + 1, q), b1 = loop(j + 1, q + 1);
      mesh.tris.push_back({a0, b0, b1});
      mesh.tris.push_back({a0, b1, a1});
    }
  // Bottom (j = 0, facing down) and deck (j = nz, facing up): rows from port to starboard.
  for (int j : {0, nz}) {
    const double z = s.depth * j / nz;
    const bool up = j == nz;
    std::vector<std::vector<int>> row(m + 1, std::vector<int>(ny + 1));
    for (int k = 0; k <= ny; ++k) row[0][k] = loop(j, 0);
    for (int i = 1; i <= m; ++i) {
      row[i][0] = loop(j, i);
      row[i][ny] = loop(j, 2 * m + ny - i);
      for (int k = 1; k < ny; ++k) {
        if (i == m) {
          row[i][k] = loop(j, m + k);
        } else {
          const Vec3 p = port(i, z);
          row[i][k] = static_cast<int>(mesh.vertices.size());
          mesh.vertices.push_back({p.x, p.y * (1 - 2.0 * k / ny), z});
        }
      }
    }
    auto tri = [&](int a, int b, int c) {
      if (up)
        mesh.tris.push_back({a, b, c});
      else
        mesh.tris.push_back({a, c, b});
    };
    for (int k = 0; k < ny; ++k) tri(row[0][0], row[1][k], row[1][k + 1]);
    for (int i = 1; i < m; ++i)
      for (int k = 0; k < ny; ++k) {
        tri(row[i][k], row[i + 1][k], row[i + 1][k + 1]);
        tri(row[i][k], row[i + 1][k + 1], row[i][k + 1]);
      }
  }
  if (s.stern_run > 0)
    for (Vec3& v : mesh.vertices) {
      if (v.x >= x_run) continue;
      const double f = (x_run - v.x) / s.stern_run;  // 0 at the run's start, 1 at the transom
      const double bottom = f * s.transom_rise;
      v.y *= 1 - f * (1 - transom_half / half);
      v.z = bottom + v.z * (s.depth - bottom) / s.depth;
    }
  check_hull(mesh, "generated hull");
  return mesh;
}

}  // namespace icedem
