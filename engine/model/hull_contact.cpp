#include "model/hull_contact.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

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

namespace {

// Grid coordinate of x along axis a, clamped to the grid.
int hull_cell(const HullGeometry& H, double x, int a) {
  return std::clamp(static_cast<int>(std::floor((x - H.lo[a]) / H.cell)), 0, H.dims[a] - 1);
}

}  // namespace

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
  // Pseudonormals (Baerentzen and Aanaes 2005): an edge's is the sum of its two faces'
  // normals (the face across holds the reversed directed edge); a vertex's is the sum of its
  // faces' normals, each weighted by the face's angle at the vertex.
  std::map<std::pair<int, int>, int> owner;
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) owner[{mesh.tris[t][k], mesh.tris[t][(k + 1) % 3]}] = t;
  H.edge_normal.assign(3 * nt, Vec3{});
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      auto it = owner.find({mesh.tris[t][(k + 1) % 3], mesh.tris[t][k]});
      H.edge_normal[3 * t + k] =
          H.normal[t] + (it != owner.end() ? H.normal[it->second] : H.normal[t]);
    }
  const int nv = static_cast<int>(mesh.vertices.size());
  H.vertex_normal.assign(nv, Vec3{});
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = mesh.vertices[mesh.tris[t][k]];
      const Vec3 e1 = mesh.vertices[mesh.tris[t][(k + 1) % 3]] - v;
      const Vec3 e2 = mesh.vertices[mesh.tris[t][(k + 2) % 3]] - v;
      const double c = dot(e1, e2) / std::sqrt(norm2(e1) * norm2(e2));
      H.vertex_normal[mesh.tris[t][k]] += H.normal[t] * std::acos(std::clamp(c, -1.0, 1.0));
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
  H.tri_lo.resize(nt);
  H.tri_hi.resize(nt);
  for (int t = 0; t < nt; ++t) {
    Vec3 lo = mesh.vertices[mesh.tris[t][0]], hi = lo;
    for (int k = 1; k < 3; ++k) {
      const Vec3& v = mesh.vertices[mesh.tris[t][k]];
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
    H.tri_lo[t] = lo;
    H.tri_hi[t] = hi;
    for (int x = hull_cell(H, lo.x, 0); x <= hull_cell(H, hi.x, 0); ++x)
      for (int y = hull_cell(H, lo.y, 1); y <= hull_cell(H, hi.y, 1); ++y)
        for (int z = hull_cell(H, lo.z, 2); z <= hull_cell(H, hi.z, 2); ++z)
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

// Pseudonormal of the feature a closest point lies on: its sign against q - point tells
// whether q is outside (+) or inside (-) the closed mesh.
Vec3 pseudonormal(const HullGeometry& H, int t, Feature f) {
  switch (f) {
    case Feature::kFace:
      return H.normal[t];
    case Feature::kEdgeAB:
      return H.edge_normal[3 * t];
    case Feature::kEdgeBC:
      return H.edge_normal[3 * t + 1];
    case Feature::kEdgeCA:
      return H.edge_normal[3 * t + 2];
    case Feature::kVertexA:
      return H.vertex_normal[H.mesh.tris[t][0]];
    case Feature::kVertexB:
      return H.vertex_normal[H.mesh.tris[t][1]];
    case Feature::kVertexC:
      return H.vertex_normal[H.mesh.tris[t][2]];
  }
  return H.normal[t];
}

}  // namespace

namespace {

Vec3 to_ship(const ShipPose& pose, const Vec3& q) {
  return transpose_times(pose.rot, q - pose.position);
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
  remove_particles(P, B, new_index, kept);
  return n - kept;
}

void HullContactScratch::reset(int n) {
  force.assign(n, {});
  moment.assign(n, {});
  count.assign(n, 0);
  tri.assign(n, 0);
  fn.assign(n, 0);
  searched_at.assign(n, {});
  near_count.assign(n, kHullNoList);
  near.assign(static_cast<size_t>(n) * kHullNear, 0);
}

HullStepResult hull_contact_forces(Particles& P, const HullGeometry& H, const ShipPose& pose,
                                   const WallParams& wp, bool clamp_normal, double dt,
                                   HullContactScratch& s, SphereSet only) {
  const int n = only.size(P.size());
  const double zeta = damping_ratio(wp.restitution);
  const Mat3& R = pose.rot;
  double work = 0, dissipated = 0, elastic = 0, particle_work = 0, crushing = 0, friction = 0;
  int searched = 0;
  const double sigma_c = wp.crushing_strength;
  if (sigma_c > 0 && P.crushed.size() != P.pos.size())
    throw std::logic_error(
        "hull_contact_forces: wall.crushing_strength > 0 needs Particles::crushed"
        " sized to the particles");
  double* crushed = sigma_c > 0 ? P.crushed.data() : nullptr;
#pragma omp parallel for schedule(static) \
    reduction(+ : work, dissipated, elastic, particle_work, crushing, friction, searched)
  for (int k = 0; k < n; ++k) {
    const int i = only[k];  // a sphere not listed (asleep) was emptied outside the hull's zone
    s.count[i] = 0;         // force, moment, tri and fn are read only where it is 1
    const double r = P.radius[i];
    const Vec3 q = transpose_times(R, P.pos[i] - pose.position);  // ship frame
    if (q.x < H.lo.x - r || q.x > H.hi.x + r || q.y < H.lo.y - r || q.y > H.hi.y + r ||
        q.z < H.lo.z - r || q.z > H.hi.z + r)
      continue;
    // The closest point of the surface within r: the nearest triangle's, ties to the lowest
    // index (the triangles sharing an edge or vertex all find the same point). The candidates
    // are the triangles whose box overlaps the sphere's; each is probed, and the nearest kept.
    const double r2 = r * r;
    const Vec3 slo = q - Vec3{r, r, r}, shi = q + Vec3{r, r, r};
    Probe best{Feature::kFace, {}, r2};
    int best_t = -1;
    auto overlaps = [&](int t, const Vec3& blo, const Vec3& bhi) {  // t's box and [blo, bhi]
      const Vec3 &tlo = H.tri_lo[t], &thi = H.tri_hi[t];
      return !(tlo.x > bhi.x || tlo.y > bhi.y || tlo.z > bhi.z || thi.x < blo.x || thi.y < blo.y ||
               thi.z < blo.z);
    };
    auto candidate = [&](int t) { return overlaps(t, slo, shi); };  // the sphere's box
    auto keep_nearest = [&](int t, const Probe& pr) {
      if (pr.dist2 < best.dist2 || (pr.dist2 == best.dist2 && best_t >= 0 && t < best_t))
        best = pr, best_t = t;
    };
    // The grid cells the box of half-width `reach` about q overlaps, and in them every triangle
    // whose box overlaps that box, each once: a triangle is listed in every cell its box
    // overlaps, so it is taken only in the cell that holds the lower corner of the overlap of
    // its box and the search's. No list to fill and no cap (a cap silently dropped contacts on
    // finely meshed hulls, issue 17). Every triangle nearer than `reach` is among them.
    auto search_grid = [&](double reach, auto&& visit) {
      int lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        lo[a] = hull_cell(H, q[a] - reach, a);
        hi[a] = hull_cell(H, q[a] + reach, a);
      }
      const Vec3 blo = q - Vec3{reach, reach, reach}, bhi = q + Vec3{reach, reach, reach};
      for (int x = lo[0]; x <= hi[0]; ++x)
        for (int y = lo[1]; y <= hi[1]; ++y)
          for (int z = lo[2]; z <= hi[2]; ++z) {
            const int cell = (x * H.dims[1] + y) * H.dims[2] + z;
            for (int e = H.cell_start[cell]; e < H.cell_start[cell + 1]; ++e) {
              const int t = H.cell_tris[e];
              if (!overlaps(t, blo, bhi)) continue;
              const Vec3& tlo = H.tri_lo[t];
              if (hull_cell(H, std::max(tlo.x, blo.x), 0) != x ||
                  hull_cell(H, std::max(tlo.y, blo.y), 1) != y ||
                  hull_cell(H, std::max(tlo.z, blo.z), 2) != z)
                continue;  // taken in another cell
              visit(t);
            }
          }
    };
    // The skin (hull_contact.h), less 1 um for the rounding of the distances (1e-13 m here).
    const double skin = 0.25 * r, margin = 1e-6;
    const uint8_t listed = s.near_count[i];
    const bool within =
        listed != kHullNoList && norm2(q - s.searched_at[i]) < (skin - margin) * (skin - margin);
    int32_t* near = s.near.data() + static_cast<size_t>(i) * kHullNear;
    if (within && listed != kHullOverflow) {
      for (int k2 = 0; k2 < listed; ++k2) {  // the listed triangles, as the grid would give them
        const int t = near[k2];
        if (candidate(t)) keep_nearest(t, probe(H, t, q));
      }
    } else if (within) {  // too many near: the grid within r, every step
      ++searched;
      search_grid(r, [&](int t) { keep_nearest(t, probe(H, t, q)); });
    } else {  // list the triangles within the reach
      ++searched;
      const double reach = r + skin;
      int found = 0;
      search_grid(reach, [&](int t) {
        const Probe pr = probe(H, t, q);
        if (pr.dist2 < reach * reach) {
          if (found < kHullNear) near[found] = t;
          ++found;
        }
        if (candidate(t)) keep_nearest(t, pr);
      });
      s.near_count[i] = found <= kHullNear ? static_cast<uint8_t>(found) : kHullOverflow;
      s.searched_at[i] = q;
    }
    if (best_t < 0) continue;  // nothing within r
    // Signed distance and outward contact normal (hull to sphere), ship frame.
    const Vec3 pn = pseudonormal(H, best_t, best.feature);
    const double dist = std::sqrt(best.dist2);
    const double sign = dot(q - best.point, pn) >= 0 ? 1.0 : -1.0;
    const Vec3 nrm = dist > 1e-12 * r ? (q - best.point) * (sign / dist) : pn / norm(pn);
    double overlap = r - sign * dist;
    // World frame: contact normal and the hull's velocity at the point.
    const Vec3 nw = R * nrm;
    const Vec3 pw_rel = R * best.point;
    const Vec3 v_hull = pose.velocity + cross(pose.omega, pw_rel);
    const Vec3 v_rel = P.vel[i] + cross(P.omega[i], nw * -r) - v_hull;
    const double vn = dot(v_rel, nw);
    const Vec3 vt = v_rel - nw * vn;
    const double cn = 2 * zeta * std::sqrt(P.mass[i] * wp.kn);  // eq. [5], wall of infinite mass
    double fn = 0;
    double normal_loss = cn * vn * vn;  // W, the normal damper's
    if (crushed) {
      // Crushing: the spring acts on the elastic part of the overlap, capped at sigma_c A.
      const double total = overlap, gone = crushed[i];
      overlap = total - gone;
      if (overlap <= 0) continue;  // the sphere sits in its own crushed face: no contact
      auto area = [r](double d) { return d < r ? kPi * (2 * r * d - d * d) : kPi * r * r; };
      const double cap = sigma_c * area(total);
      fn = wp.kn * overlap - cn * vn;  // eq. [3] on the elastic part
      if (clamp_normal && fn < 0) fn = 0;
      // A sphere crushes at most to its centre (delta_c <= r): past it, the rest of the overlap
      // is elastic, eq. [3] uncapped, so no sphere is crushed through into the hull, where the
      // contact search, which looks within r of the surface, would lose it.
      const bool crushable = gone < r;
      if (crushable && wp.kn * overlap > cap) {  // the ice crushes: the spring holds the cap
        // The work of crushing, sigma_c A d(delta_c), by the midpoint rule over the step: while
        // the ice crushes, the elastic part stays near cap / K, so the overlap moved with
        // delta_c, and A is taken half the crushed increment back.
        const double now_gone = std::min(total - cap / wp.kn, r), grown = now_gone - gone;
        const double w_crush = sigma_c * area(total - 0.5 * grown) * grown;
        crushing += w_crush;
        dissipated += w_crush;
        crushed[i] = now_gone;
        overlap = total - now_gone;
        fn = now_gone < r ? cap : std::max(wp.kn * overlap - cn * vn, 0.0);
      } else if (crushable && fn > cap) {
        fn = cap;  // the damper does not push past the crushing pressure either
      }
      normal_loss = -(fn - wp.kn * overlap) * vn;  // what the normal force adds to the spring's
    } else {
      fn = wp.kn * overlap - cn * vn;  // eq. [3]
      if (clamp_normal && fn < 0) fn = 0;
    }
    // Coulomb friction, regularised by the tangential damper C_s = 0.5 C_n at low slip.
    const double vtl = norm(vt);
    const double ftm = vtl > 0 ? std::min(wp.friction * std::abs(fn), 0.5 * cn * vtl) : 0.0;
    const Vec3 ft = vtl > 0 ? vt * (-ftm / vtl) : Vec3{};
    const Vec3 f = nw * fn + ft;  // on the particle
    work += dot(f, v_hull) * dt;
    particle_work += (dot(f, v_rel) + dot(f, v_hull)) * dt;  // F . v + T . w of the sphere
    dissipated += (normal_loss + ftm * vtl) * dt;
    friction += ftm * vtl * dt;
    elastic += 0.5 * wp.kn * overlap * overlap;
    s.count[i] = 1;
    s.tri[i] = best_t;
    s.fn[i] = static_cast<float>(std::abs(fn));
    s.moment[i] = cross(pw_rel, -f);
    P.force[i] += f;
    P.torque[i] += cross(nw * -r, ft);
    s.force[i] = -f;
  }
  return {work, dissipated, elastic, particle_work, crushing, searched, friction};
}

}  // namespace icedem
