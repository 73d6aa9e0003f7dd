// Orbit camera and the named views. World frame: x forward (the ship's course), y port,
// z up; the camera orbits `target` at `distance`, at azimuth `yaw` and elevation `pitch`.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "view/state_view.h"

namespace icedem::render {

using Mat4 = std::array<float, 16>;  // column-major, as OpenGL takes it

struct Camera {
  Vec3 target;           // m, the point orbited and looked at
  double yaw = 2.6;      // rad, direction from target to eye, 0 = +x, ccw from above
  double pitch = 0.6;    // rad, elevation of the eye above the target's horizon
  double distance = 50;  // m, eye to target
  double fov_y = 0.7;    // rad, vertical field of view

  Vec3 eye() const;
  Vec3 forward() const;  // unit, eye towards target
  Vec3 right() const;    // unit, screen right
  Vec3 up() const;       // unit, screen up

  // Mouse interaction (pixels of drag, wheel steps). `height` is the viewport height.
  void orbit(double dx_px, double dy_px);
  void pan(double dx_px, double dy_px, int height);
  void zoom(double steps);

  Mat4 view_matrix() const;
  Mat4 projection(double aspect, double scene_radius) const;
};

// What the named views frame, taken from a StateView alone.
struct SceneBounds {
  bool has_ice = false, has_hull = false;
  Vec3 ice_lo, ice_hi;    // m, box of particle centres
  Vec3 hull_lo, hull_hi;  // m, box of hull vertices
  Vec3 lo, hi;            // m, union
  Vec3 bow;               // m, most forward hull point, at the water level
  Vec3 ship_forward{1, 0, 0};
  double hull_length = 0;  // m, along ship_forward
  double water_level = 0;  // m
  double radius() const;   // m, half the diagonal of the union box
};

SceneBounds scene_bounds(const StateView& view);

// "overview", "bow", "top", "side", "under".
const std::vector<std::string>& view_names();
std::string view_names_joined();  // "overview, bow, top, side, under"
bool is_view_name(const std::string& name);
// Sets the camera for a named view; false if the name is unknown.
bool named_view(const std::string& name, const SceneBounds& b, double aspect, Camera* cam);

// A ray through pixel (px, py) (top-left origin) of a w x h viewport.
void pixel_ray(const Camera& cam, double px, double py, int w, int h, Vec3* origin, Vec3* dir);
// Index of the nearest particle hit by the ray, or -1 (CPU ray-sphere test).
int pick_particle(const StateView& view, const Vec3& origin, const Vec3& dir);

}  // namespace icedem::render
