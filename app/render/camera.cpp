#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace icedem::render {

namespace {
constexpr double kMaxPitch = 1.5620;  // just short of vertical, so "up" stays defined

Vec3 unit(const Vec3& v) {
  const double n = norm(v);
  return n > 0 ? v / n : Vec3{0, 0, 1};
}
Vec3 vmin(const Vec3& a, const Vec3& b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
Vec3 vmax(const Vec3& a, const Vec3& b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
}  // namespace

Vec3 Camera::eye() const {
  const Vec3 off{std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
  return target + off * distance;
}
Vec3 Camera::forward() const {
  return unit(target - eye());
}
Vec3 Camera::right() const {
  return unit(cross(forward(), Vec3{0, 0, 1}));
}
Vec3 Camera::up() const {
  return cross(right(), forward());
}

void Camera::orbit(double dx_px, double dy_px) {
  yaw -= dx_px * 0.008;
  pitch = std::clamp(pitch + dy_px * 0.008, -kMaxPitch, kMaxPitch);
}

void Camera::pan(double dx_px, double dy_px, int height) {
  // One pixel moves the target by the size of a pixel at the target's depth.
  const double m = 2.0 * distance * std::tan(fov_y / 2) / std::max(1, height);
  target += right() * (-dx_px * m) + up() * (dy_px * m);
}

void Camera::zoom(double steps) {
  distance = std::clamp(distance * std::pow(0.88, steps), 0.2, 1e5);
}

Mat4 Camera::view_matrix() const {
  const Vec3 e = eye(), f = forward(), r = right(), u = up();
  Mat4 m{};
  m[0] = float(r.x), m[4] = float(r.y), m[8] = float(r.z), m[12] = float(-dot(r, e));
  m[1] = float(u.x), m[5] = float(u.y), m[9] = float(u.z), m[13] = float(-dot(u, e));
  m[2] = float(-f.x), m[6] = float(-f.y), m[10] = float(-f.z), m[14] = float(dot(f, e));
  m[15] = 1;
  return m;
}

Mat4 Camera::projection(double aspect, double scene_radius) const {
  // Near plane scales with the distance so the depth buffer keeps its precision.
  const double znear = std::max(0.01, distance * 0.01);
  const double zfar = distance + 8.0 * scene_radius + 100.0;  // reaches the water's far edge
  const double f = 1.0 / std::tan(fov_y / 2);
  Mat4 m{};
  m[0] = float(f / aspect);
  m[5] = float(f);
  m[10] = float((zfar + znear) / (znear - zfar));
  m[11] = -1;
  m[14] = float(2 * zfar * znear / (znear - zfar));
  return m;
}

double SceneBounds::radius() const {
  return 0.5 * norm(hi - lo);
}

SceneBounds scene_bounds(const StateView& v) {
  SceneBounds b;
  b.water_level = v.has_water ? v.water_level : 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  if (v.n_particles > 0 && v.position) {
    Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    for (int i = 0; i < v.n_particles; ++i) {
      if (!finite(v.position[i])) continue;
      lo = vmin(lo, v.position[i]);
      hi = vmax(hi, v.position[i]);
    }
    if (lo.x <= hi.x) b.has_ice = true, b.ice_lo = lo, b.ice_hi = hi;
  }
  if (v.n_triangles > 0 && v.hull_vertices) {
    Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    b.ship_forward = {std::cos(v.ship_heading), std::sin(v.ship_heading), 0};
    double fmax = -inf, fmin = inf;
    for (int k = 0; k < 3 * v.n_triangles; ++k) {
      const Vec3& p = v.hull_vertices[k];
      lo = vmin(lo, p);
      hi = vmax(hi, p);
      const double f = dot(p - v.ship_position, b.ship_forward);
      if (f > fmax) fmax = f, b.bow = p;
      fmin = std::min(fmin, f);
    }
    b.has_hull = true;
    b.hull_lo = lo, b.hull_hi = hi;
    b.hull_length = fmax - fmin;
    b.bow.z = b.water_level;
  }
  if (b.has_ice && b.has_hull) {
    b.lo = vmin(b.ice_lo, b.hull_lo), b.hi = vmax(b.ice_hi, b.hull_hi);
  } else if (b.has_ice) {
    b.lo = b.ice_lo, b.hi = b.ice_hi;
  } else if (b.has_hull) {
    b.lo = b.hull_lo, b.hi = b.hull_hi;
  } else {
    b.lo = {-10, -10, -1}, b.hi = {10, 10, 1};
  }
  if (!b.has_hull) b.bow = {b.lo.x, 0.5 * (b.lo.y + b.hi.y), b.water_level};
  return b;
}

const std::vector<std::string>& view_names() {
  static const std::vector<std::string> names = {"overview", "bow", "top", "side", "under"};
  return names;
}

std::string view_names_joined() {
  std::string s;
  for (const auto& n : view_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

bool is_view_name(const std::string& name) {
  const auto& n = view_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

namespace {
// Distance at which every corner of [lo, hi] fits the frustum of `cam` (orientation set).
double fit_distance(const Camera& cam, const Vec3& lo, const Vec3& hi, double aspect) {
  Camera c = cam;
  c.distance = 1;
  const Vec3 f = c.forward(), r = c.right(), u = c.up();
  // A narrower frame than the viewport leaves room for the colour bars on the right.
  const double ty = std::tan(cam.fov_y / 2), tx = ty * aspect * 0.8;
  double d = 0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 p{(k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z};
    const Vec3 q = p - cam.target;
    const double zf = -dot(q, f);  // towards the eye
    d = std::max({d, zf + std::abs(dot(q, r)) / tx, zf + std::abs(dot(q, u)) / ty});
  }
  return d * 1.04;
}
}  // namespace

bool named_view(const std::string& name, const SceneBounds& b, double aspect, Camera* cam) {
  if (!is_view_name(name)) return false;
  const double heading = std::atan2(b.ship_forward.y, b.ship_forward.x);
  Camera c = *cam;
  c.fov_y = 0.7;
  if (name == "overview") {
    c.target = (b.lo + b.hi) * 0.5;
    c.yaw = heading + 2.4;  // behind the ship, on its port side
    c.pitch = 0.55;
    c.distance = fit_distance(c, b.lo, b.hi, aspect);
  } else if (name == "top") {
    c.target = (b.lo + b.hi) * 0.5;
    c.yaw = -kPi / 2;  // +x to the right, +y up on screen
    c.pitch = kMaxPitch;
    c.distance = fit_distance(c, b.lo, b.hi, aspect);
  } else if (name == "side") {
    c.target = (b.lo + b.hi) * 0.5;
    c.target.z = b.water_level;
    c.yaw = -kPi / 2;  // from starboard: the ship moves left to right
    c.pitch = 0.03;
    c.distance = fit_distance(c, b.lo, b.hi, aspect);
  } else if (name == "bow") {
    const double len = b.has_hull ? b.hull_length : 20.0;
    c.target = b.bow;        // the stem at the water line, where the ice fails
    c.yaw = heading + 1.15;  // abreast of the bow, a little ahead, on its port side
    c.pitch = 0.7;           // high enough to see over the ice into the crack at the stem
    c.distance = std::max(4.0, 0.45 * len);
  } else {  // under
    const double len = b.has_hull ? b.hull_length : 20.0;
    c.target = b.bow - b.ship_forward * (0.15 * len);
    c.target.z = b.water_level - 0.5;
    c.yaw = heading + 2.0;
    c.pitch = -0.35;
    c.distance = std::max(5.0, 0.7 * len);
  }
  *cam = c;
  return true;
}

void pixel_ray(const Camera& cam, double px, double py, int w, int h, Vec3* origin, Vec3* dir) {
  const double ty = std::tan(cam.fov_y / 2), tx = ty * double(w) / std::max(1, h);
  const double sx = (2.0 * (px + 0.5) / std::max(1, w) - 1.0) * tx;
  const double sy = (1.0 - 2.0 * (py + 0.5) / std::max(1, h)) * ty;
  *origin = cam.eye();
  *dir = unit(cam.forward() + cam.right() * sx + cam.up() * sy);
}

int pick_particle(const StateView& v, const Vec3& o, const Vec3& d) {
  int best = -1;
  double best_t = std::numeric_limits<double>::infinity();
  for (int i = 0; i < v.n_particles; ++i) {
    const Vec3 oc = v.position[i] - o;
    const double b = dot(oc, d);
    if (b <= 0) continue;
    const double r = v.radius ? v.radius[i] : 0.1;
    const double disc = b * b - (norm2(oc) - r * r);
    if (disc < 0) continue;
    const double t = b - std::sqrt(disc);
    if (t < best_t) best_t = t, best = i;
  }
  return best;
}

}  // namespace icedem::render
