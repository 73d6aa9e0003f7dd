#include "model/hull_contact.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "model/contact_model.h"

namespace icedem {

Feature closest_point_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                               Vec3* out) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return *out = a, Feature::kVertexA;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return *out = b, Feature::kVertexB;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return *out = a + ab * (d1 / (d1 - d3)), Feature::kEdgeAB;
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return *out = c, Feature::kVertexC;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return *out = a + ac * (d2 / (d2 - d6)), Feature::kEdgeCA;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return *out = b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))), Feature::kEdgeBC;
  const double denom = 1.0 / (va + vb + vc);
  *out = a + ab * (vb * denom) + ac * (vc * denom);
  return Feature::kFace;
}

HullGeometry make_hull_geometry(const TriMesh& mesh, double cell) {
  HullGeometry H;
  H.mesh = mesh;
  const int nt = mesh.size();
  H.normal.resize(nt);
  H.area.resize(nt);
  for (int t = 0; t < nt; ++t) {
    H.normal[t] = triangle_normal(mesh, t);
    H.area[t] = triangle_area(mesh, t);
  }
  // Edge neighbours: the triangle holding the reversed directed edge.
  std::map<std::pair<int, int>, int> owner;
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) owner[{mesh.tris[t][k], mesh.tris[t][(k + 1) % 3]}] = t;
  H.across.assign(3 * nt, -1);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      auto it = owner.find({mesh.tris[t][(k + 1) % 3], mesh.tris[t][k]});
      if (it != owner.end()) H.across[3 * t + k] = it->second;
    }
  const int nv = static_cast<int>(mesh.vertices.size());
  H.vert_start.assign(nv + 1, 0);
  for (const auto& tri : mesh.tris)
    for (int k = 0; k < 3; ++k) H.vert_start[tri[k] + 1]++;
  for (int v = 0; v < nv; ++v) H.vert_start[v + 1] += H.vert_start[v];
  H.vert_tris.resize(3 * nt);
  std::vector<int> fill(nv, 0);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.tris[t][k];
      H.vert_tris[H.vert_start[v] + fill[v]++] = t;
    }
  // Uniform grid over the bounding box.
  H.lo = H.hi = nv ? mesh.vertices[0] : Vec3{};
  for (const auto& v : mesh.vertices) {
    H.lo = {std::min(H.lo.x, v.x), std::min(H.lo.y, v.y), std::min(H.lo.z, v.z)};
    H.hi = {std::max(H.hi.x, v.x), std::max(H.hi.y, v.y), std::max(H.hi.z, v.z)};
  }
  H.cell = cell;
  for (;;) {
    long long total = 1;
    for (int a = 0; a < 3; ++a) {
      H.dims[a] = static_cast<int>((H.hi[a] - H.lo[a]) / H.cell) + 1;
      total *= H.dims[a];
    }
    if (total <= 4'000'000) break;
    H.cell *= 1.5;
  }
  const int ncell = H.dims[0] * H.dims[1] * H.dims[2];
  std::vector<std::vector<int32_t>> lists(ncell);
  auto coord = [&](double x, int a) {
    return std::clamp(static_cast<int>(std::floor((x - H.lo[a]) / H.cell)), 0, H.dims[a] - 1);
  };
  for (int t = 0; t < nt; ++t) {
    Vec3 lo = mesh.vertices[mesh.tris[t][0]], hi = lo;
    for (int k = 1; k < 3; ++k) {
      const Vec3& v = mesh.vertices[mesh.tris[t][k]];
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
    for (int x = coord(lo.x, 0); x <= coord(hi.x, 0); ++x)
      for (int y = coord(lo.y, 1); y <= coord(hi.y, 1); ++y)
        for (int z = coord(lo.z, 2); z <= coord(hi.z, 2); ++z)
          lists[(x * H.dims[1] + y) * H.dims[2] + z].push_back(t);
  }
  H.cell_start.assign(ncell + 1, 0);
  for (int c = 0; c < ncell; ++c)
    H.cell_start[c + 1] = H.cell_start[c] + static_cast<int>(lists[c].size());
  H.cell_tris.reserve(H.cell_start[ncell]);
  for (const auto& l : lists) H.cell_tris.insert(H.cell_tris.end(), l.begin(), l.end());
  return H;
}

namespace {

struct Probe {
  Feature feature;
  Vec3 point;
  double dist2;
};

Probe probe(const HullGeometry& H, int t, const Vec3& q) {
  const auto& tri = H.mesh.tris[t];
  Probe p;
  p.feature = closest_point_triangle(q, H.mesh.vertices[tri[0]], H.mesh.vertices[tri[1]],
                                     H.mesh.vertices[tri[2]], &p.point);
  p.dist2 = norm2(q - p.point);
  return p;
}

bool is_edge(Feature f) {
  return f == Feature::kEdgeAB || f == Feature::kEdgeBC || f == Feature::kEdgeCA;
}
int edge_index(Feature f) {
  return f == Feature::kEdgeAB ? 0 : (f == Feature::kEdgeBC ? 1 : 2);
}
int vertex_index(Feature f) {
  return f == Feature::kVertexA ? 0 : (f == Feature::kVertexB ? 1 : 2);
}

// Decides whether triangle t owns the contact with a sphere at q, so that a contact on an
// edge or vertex shared by several triangles is counted once, and an edge or vertex inside
// a face's region (a flat or concave join) is left to that face.
bool owns(const HullGeometry& H, int t, const Probe& pr, const Vec3& q, double r2) {
  if (pr.feature == Feature::kFace) return true;
  if (is_edge(pr.feature)) {
    const int k = edge_index(pr.feature);
    const int u = H.across[3 * t + k];
    if (u < 0) return true;
    const Probe pu = probe(H, u, q);
    if (pu.feature == Feature::kFace && pu.dist2 < r2) return false;
    if (is_edge(pu.feature)) {
      const int ku = edge_index(pu.feature);
      const bool same = H.across[3 * u + ku] == t;
      if (same && u < t) return false;
    }
    return true;
  }
  const int v = H.mesh.tris[t][vertex_index(pr.feature)];
  for (int e = H.vert_start[v]; e < H.vert_start[v + 1]; ++e) {
    const int u = H.vert_tris[e];
    if (u == t) continue;
    const Probe pu = probe(H, u, q);
    if (pu.dist2 < r2 && pu.feature != Feature::kVertexA && pu.feature != Feature::kVertexB &&
        pu.feature != Feature::kVertexC)
      return false;  // a face or edge of a neighbour is at least as close
    if (u < t && pu.dist2 < r2 && H.mesh.tris[u][vertex_index(pu.feature)] == v) return false;
  }
  return true;
}

}  // namespace

namespace {

Vec3 to_ship(const ShipPose& pose, const Vec3& q) {
  const Vec3 rel = q - pose.position;
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  return {c * rel.x + s * rel.y, -s * rel.x + c * rel.y, rel.z};
}

}  // namespace

bool inside_hull(const HullGeometry& H, const ShipPose& pose, const Vec3& qw) {
  const Vec3 q = to_ship(pose, qw);
  if (q.x < H.lo.x || q.x > H.hi.x || q.y < H.lo.y || q.y > H.hi.y || q.z < H.lo.z || q.z > H.hi.z)
    return false;
  const int cx =
      std::clamp(static_cast<int>(std::floor((q.x - H.lo.x) / H.cell)), 0, H.dims[0] - 1);
  const int cy =
      std::clamp(static_cast<int>(std::floor((q.y - H.lo.y) / H.cell)), 0, H.dims[1] - 1);
  const int cz =
      std::clamp(static_cast<int>(std::floor((q.z - H.lo.z) / H.cell)), 0, H.dims[2] - 1);
  std::vector<int32_t> seen;
  int crossings = 0;
  for (int z = cz; z < H.dims[2]; ++z) {
    const int cell = (cx * H.dims[1] + cy) * H.dims[2] + z;
    for (int e = H.cell_start[cell]; e < H.cell_start[cell + 1]; ++e) {
      const int t = H.cell_tris[e];
      if (std::find(seen.begin(), seen.end(), t) != seen.end()) continue;
      seen.push_back(t);
      const auto& tri = H.mesh.tris[t];
      const Vec3 a = H.mesh.vertices[tri[0]], b = H.mesh.vertices[tri[1]],
                 c = H.mesh.vertices[tri[2]];
      // Is (q.x, q.y) in the triangle's projection? Edge functions with the top-left rule: a
      // point on an edge belongs to the triangle only if that edge is a top or left edge of
      // it, so a ray through an edge two triangles share (the diagonal of a split quad) is
      // counted once, not twice (which would flip the parity).
      const double d = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
      if (d == 0) continue;  // vertical triangle: the ray runs along it
      const Vec3 v[3] = {a, d > 0 ? b : c, d > 0 ? c : b};  // counter-clockwise seen from above
      bool in = true;
      for (int k = 0; k < 3 && in; ++k) {
        const Vec3 &p0 = v[k], &p1 = v[(k + 1) % 3];
        const double w = (p1.x - p0.x) * (q.y - p0.y) - (p1.y - p0.y) * (q.x - p0.x);
        const bool top_left = (p1.y == p0.y && p1.x < p0.x) || p1.y < p0.y;
        in = w > 0 || (w == 0 && top_left);
      }
      if (!in) continue;
      const double l1 = ((b.y - c.y) * (q.x - c.x) + (c.x - b.x) * (q.y - c.y)) / d;
      const double l2 = ((c.y - a.y) * (q.x - c.x) + (a.x - c.x) * (q.y - c.y)) / d;
      const double l3 = 1 - l1 - l2;
      const double z_hit = l1 * a.z + l2 * b.z + l3 * c.z;
      if (z_hit > q.z) ++crossings;
    }
  }
  return crossings % 2 == 1;
}

int remove_particles_in_hull(Particles& P, Bonds& B, const HullGeometry& H, const ShipPose& pose) {
  const int n = P.size();
  std::vector<int32_t> new_index(n, -1);
  int kept = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3 q = to_ship(pose, P.pos[k]);
    const double r = P.radius[k];
    bool drop = inside_hull(H, pose, P.pos[k]);
    if (!drop && q.x > H.lo.x - r && q.x < H.hi.x + r && q.y > H.lo.y - r && q.y < H.hi.y + r &&
        q.z > H.lo.z - r && q.z < H.hi.z + r) {
      for (int t = 0; t < H.mesh.size() && !drop; ++t) {
        const auto& tri = H.mesh.tris[t];
        Vec3 p;
        closest_point_triangle(q, H.mesh.vertices[tri[0]], H.mesh.vertices[tri[1]],
                               H.mesh.vertices[tri[2]], &p);
        drop = norm2(q - p) < r * r;
      }
    }
    if (!drop) new_index[k] = kept++;
  }
  if (kept == n) return 0;
  // Compact in place (new_index[k] <= k, so a forward pass never overwrites what it has yet
  // to read), then trim each array: a copy of the whole state would double the memory a
  // large cover needs at the start. Trimming reallocates one array at a time.
  auto compact = [](auto& v, const std::vector<int32_t>& to, int count) {
    if (v.size() != to.size()) return;  // an array not in use
    for (size_t k = 0; k < to.size(); ++k)
      if (to[k] >= 0) v[to[k]] = v[k];
    v.resize(count);
    v.shrink_to_fit();
  };
  P.for_each_array([&](auto& v) { compact(v, new_index, kept); });
  // A bond stays if both its spheres do; its ends are renumbered.
  const int nb0 = B.size();
  std::vector<int32_t> bond_to(nb0, -1);
  int nb = 0;
  for (int b = 0; b < nb0; ++b)
    if (new_index[B.i[b]] >= 0 && new_index[B.j[b]] >= 0) bond_to[b] = nb++;
  for (int b = 0; b < nb0; ++b) B.i[b] = new_index[B.i[b]], B.j[b] = new_index[B.j[b]];
  B.for_each_array([&](auto& v) { compact(v, bond_to, nb); });
  return n - kept;
}

HullStepResult hull_contact_forces(Particles& P, const HullGeometry& H, const ShipPose& pose,
                                   const WallParams& wp, bool clamp_normal, double dt,
                                   HullContactScratch& s) {
  const int n = P.size();
  const double zeta = damping_ratio(wp.restitution);
  const double c = std::cos(pose.heading), sn = std::sin(pose.heading);
  double work = 0, dissipated = 0, elastic = 0;
#pragma omp parallel for schedule(static) reduction(+ : work, dissipated, elastic)
  for (int i = 0; i < n; ++i) {
    s.count[i] = 0;
    s.force[i] = Vec3{};
    s.yaw[i] = 0;
    const double r = P.radius[i];
    const Vec3 rel = P.pos[i] - pose.position;
    const Vec3 q{c * rel.x + sn * rel.y, -sn * rel.x + c * rel.y, rel.z};  // ship frame
    if (q.x < H.lo.x - r || q.x > H.hi.x + r || q.y < H.lo.y - r || q.y > H.hi.y + r ||
        q.z < H.lo.z - r || q.z > H.hi.z + r)
      continue;
    // Candidate triangles from the grid cells the sphere overlaps.
    int cand[64];
    int nc = 0;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] =
          std::clamp(static_cast<int>(std::floor((q[a] - r - H.lo[a]) / H.cell)), 0, H.dims[a] - 1);
      hi[a] =
          std::clamp(static_cast<int>(std::floor((q[a] + r - H.lo[a]) / H.cell)), 0, H.dims[a] - 1);
    }
    for (int x = lo[0]; x <= hi[0]; ++x)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int z = lo[2]; z <= hi[2]; ++z) {
          const int cell = (x * H.dims[1] + y) * H.dims[2] + z;
          for (int e = H.cell_start[cell]; e < H.cell_start[cell + 1]; ++e) {
            const int t = H.cell_tris[e];
            bool seen = false;
            for (int k = 0; k < nc; ++k) seen |= cand[k] == t;
            if (!seen && nc < 64) cand[nc++] = t;
          }
        }
    const double r2 = r * r;
    Vec3 f_total{}, t_total{};
    for (int k = 0; k < nc; ++k) {
      const int t = cand[k];
      const Probe pr = probe(H, t, q);
      if (pr.dist2 >= r2) continue;
      const double side = dot(q - pr.point, H.normal[t]);
      Vec3 nrm;
      double overlap;
      if (pr.feature == Feature::kFace) {
        if (side <= -r) continue;  // centre deep inside: not a surface contact
        nrm = H.normal[t];
        overlap = r - side;
      } else {
        if (side < 0 || pr.dist2 == 0) continue;  // behind an edge or vertex: a face handles it
        if (!owns(H, t, pr, q, r2)) continue;
        const double dist = std::sqrt(pr.dist2);
        nrm = (q - pr.point) / dist;
        overlap = r - dist;
      }
      if (s.count[i] >= kMaxHullContacts) break;
      // World frame: contact normal (hull to sphere) and the hull's velocity at the point.
      const Vec3 nw{c * nrm.x - sn * nrm.y, sn * nrm.x + c * nrm.y, nrm.z};
      const Vec3 pw_rel{c * pr.point.x - sn * pr.point.y, sn * pr.point.x + c * pr.point.y,
                        pr.point.z};
      const Vec3 v_hull = pose.velocity + cross(Vec3{0, 0, pose.yaw_rate}, pw_rel);
      const Vec3 v_rel = P.vel[i] + cross(P.omega[i], nw * -r) - v_hull;
      const double vn = dot(v_rel, nw);
      const Vec3 vt = v_rel - nw * vn;
      const double cn = 2 * zeta * std::sqrt(P.mass[i] * wp.kn);  // eq. [5], wall of infinite mass
      double fn = wp.kn * overlap - cn * vn;                      // eq. [3]
      if (clamp_normal && fn < 0) fn = 0;
      // Coulomb friction, regularised by the tangential damper C_s = 0.5 C_n at low slip.
      const double vtl = norm(vt);
      const double ftm = vtl > 0 ? std::min(wp.friction * std::abs(fn), 0.5 * cn * vtl) : 0.0;
      const Vec3 ft = vtl > 0 ? vt * (-ftm / vtl) : Vec3{};
      const Vec3 f = nw * fn + ft;  // on the particle
      f_total += f;
      t_total += cross(nw * -r, ft);
      work += dot(f, v_hull) * dt;
      dissipated += (cn * vn * vn + ftm * vtl) * dt;
      elastic += 0.5 * wp.kn * overlap * overlap;
      const int slot = i * kMaxHullContacts + s.count[i]++;
      s.tri[slot] = t;
      s.fn[slot] = static_cast<float>(std::abs(fn));
      s.yaw[i] += cross(pw_rel, -f).z;
    }
    P.force[i] += f_total;
    P.torque[i] += t_total;
    s.force[i] = -f_total;
  }
  return {work, dissipated, elastic};
}

}  // namespace icedem
