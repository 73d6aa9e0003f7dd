#include "render/synthetic.h"

#include <algorithm>
#include <cmath>

namespace icedem::render {

void SyntheticScene::set_bond(int b, float d, uint8_t state, double break_time) {
  bond_damage[b] = d;
  bond_state[b] = state;
  bond_break_time[b] = break_time;
}

void SyntheticScene::refresh_particles() {
  std::fill(damage.begin(), damage.end(), 0.0f);
  std::fill(broken.begin(), broken.end(), 0);
  std::fill(stress.begin(), stress.end(), 0.0f);
  for (size_t b = 0; b < bond_i.size(); ++b) {
    for (int p : {bond_i[b], bond_j[b]}) {
      damage[p] = std::max(damage[p], bond_damage[b]);
      if (bond_state[b] == 2) ++broken[p];
      stress[p] = std::max(stress[p], bond_state[b] == 2 ? 0.0f : 0.3f + 0.7f * bond_damage[b]);
    }
  }
}

namespace {
// Closed hull: a box from the transom to the shoulder, then a wedge to the stem, from
// the keel (z = -draft) to the deck (z = freeboard). Triangles counter-clockwise outside.
void add_hull(SyntheticScene* s, double length, double beam, double draft, double freeboard) {
  const double bow = 0.3 * length;  // stem to shoulder
  const double hb = 0.5 * beam;
  // Outline of the waterplane, counter-clockwise from above, stem at x = 0.
  const Vec3 o[5] = {{0, 0, 0}, {-bow, hb, 0}, {-length, hb, 0}, {-length, -hb, 0}, {-bow, -hb, 0}};
  auto tri = [&](Vec3 a, Vec3 b, Vec3 c) {
    s->hull.push_back(a), s->hull.push_back(b), s->hull.push_back(c);
  };
  for (int k = 0; k < 5; ++k) {
    const Vec3 a = o[k], b = o[(k + 1) % 5];
    const Vec3 a0{a.x, a.y, -draft}, a1{a.x, a.y, freeboard}, b0{b.x, b.y, -draft},
        b1{b.x, b.y, freeboard};
    tri(a0, b0, b1);
    tri(a0, b1, a1);
  }
  for (int k = 1; k < 4; ++k) {  // deck and keel as fans from the stem
    tri({0, 0, freeboard}, {o[k].x, o[k].y, freeboard}, {o[k + 1].x, o[k + 1].y, freeboard});
    tri({0, 0, -draft}, {o[k + 1].x, o[k + 1].y, -draft}, {o[k].x, o[k].y, -draft});
  }
}
}  // namespace

SyntheticScene make_synthetic(int nx, int ny, int layers, double r, double hull_length,
                              bool damaged) {
  SyntheticScene s;
  s.time = 10.0;
  s.has_water = true;  // water level z = 0
  const double d = 2 * r;
  const double y0 = -0.5 * d * (ny - 1);
  auto id = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };
  const int n = nx * ny * layers;
  s.position.resize(n);
  s.velocity.assign(n, Vec3{});
  s.radius.assign(n, r);
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int p = id(i, j, k);
        s.position[p] = {r + d * i, y0 + d * j, 0.1 * r - r - d * k + 0.0};
        s.position[p].z += 0.0;
        // A gentle swell in speed so the speed field has something to show.
        s.velocity[p] = {0.2 * std::exp(-0.1 * (d * i)), 0, 0};
      }
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int p = id(i, j, k);
        if (i + 1 < nx) s.bond_i.push_back(p), s.bond_j.push_back(id(i + 1, j, k));
        if (j + 1 < ny) s.bond_i.push_back(p), s.bond_j.push_back(id(i, j + 1, k));
        if (k + 1 < layers) s.bond_i.push_back(p), s.bond_j.push_back(id(i, j, k + 1));
      }
  const size_t nb = s.bond_i.size();
  s.bond_damage.assign(nb, 0.0f);
  s.bond_state.assign(nb, 0);
  s.bond_break_time.assign(nb, -1.0);
  s.damage.assign(n, 0.0f);
  s.broken.assign(n, 0);
  s.stress.assign(n, 0.0f);
  const double beam = std::min(0.25 * hull_length, 0.6 * d * ny);
  add_hull(&s, hull_length, beam, 0.35 * beam, 0.15 * beam);
  s.pressure.assign(s.hull.size() / 3, 0.0);
  if (damaged) {
    // A crack front ahead of the stem: bonds within a radius are softening, a ring broken.
    const double front = 0.5 * beam;
    for (size_t b = 0; b < nb; ++b) {
      const Vec3 c = (s.position[s.bond_i[b]] + s.position[s.bond_j[b]]) * 0.5;
      const double dist = std::hypot(c.x, c.y);
      if (dist < front) {
        s.set_bond(int(b), 1.0f, 2, s.time - 5.0);
      } else if (std::abs(dist - front) < d) {
        s.set_bond(int(b), 1.0f, 2, s.time - 0.1);  // just broke: flashes
      } else if (dist < 1.8 * front) {
        s.set_bond(int(b), float(1.0 - (dist - front) / (0.8 * front)), 1, -1.0);
      }
    }
    // The bow's side faces (the first and last wall quads) carry pressure.
    for (int t : {0, 1, 8, 9}) s.pressure[t] = 2.0e5;
    s.pressure[0] = 4.0e5;
  }
  s.refresh_particles();
  return s;
}

}  // namespace icedem::render
