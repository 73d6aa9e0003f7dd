// The 3D view of a StateView: sphere impostors coloured by a chosen field, bonds as lines
// coloured by damage, the hull shaded by ice pressure; water as a deep-water background,
// a fade with depth below the surface, and the surface as a translucent plane from below.
// One renderer for the window and off-screen; it draws into whatever framebuffer is bound
// in the current context.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/colormap.h"
#include "view/state_view.h"

namespace icedem::render {

// The particle field shown by colour.
enum class ColorField { kDamage, kBroken, kSpeed, kHeight, kStress, kAwake };
const char* field_name(ColorField f);   // "damage", "broken", ...
const char* field_label(ColorField f);  // "bond damage (0..1)", ...
bool parse_field(const std::string& s, ColorField* f);
const std::vector<ColorField>& all_fields();
Colormap default_colormap(ColorField f);

enum class BondMode {
  kNone,     // no bonds
  kDamaged,  // softening and recently broken bonds only (readable at any size)
  kAll,      // every unbroken bond too (thinned above max_bond_lines)
};

struct RenderOptions {
  ColorField field = ColorField::kDamage;
  bool colormap_auto = true;  // use default_colormap(field)
  Colormap colormap = Colormap::kIce;
  bool auto_range = true;            // natural range of the field (see field_range)
  float range_lo = 0, range_hi = 1;  // used when !auto_range
  BondMode bonds = BondMode::kDamaged;
  int max_bond_lines = 400000;  // intact bonds are thinned to keep under this
  double flash_time = 0.5;      // s of simulated time a broken bond flashes
  float sphere_scale = 1.0f;    // < 1 shrinks spheres to reveal the bond lattice
  bool show_particles = true, show_hull = true, show_water = true;
  double pressure_max = 0;  // Pa for the top of the hull map; 0 = current max
  int selected = -1;        // particle to highlight
  bool msaa = false;        // 4x multisampling (about 2x the cost on llvmpipe)
};

// What was drawn, for the colour bars and legends.
struct FrameInfo {
  Colormap colormap = Colormap::kIce;
  float range_lo = 0, range_hi = 1;  // particle field range
  double pressure_max = 0;           // Pa
  int bonds_drawn = 0;
  int bonds_flashing = 0;
};

// Range of a field over the view when auto_range (damage 0..1, stress 0..1, broken
// 0..max, speed 0..max, height min..max).
void field_range(const StateView& v, ColorField f, float* lo, float* hi);

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // With a context current and gl::load() done. False and *error on a shader failure.
  bool init(std::string* error);

  // Draws into the bound framebuffer of size w x h (clears it first).
  FrameInfo draw(const StateView& view, const Camera& cam, const RenderOptions& opt, int w, int h);

  // Reads the bound framebuffer as RGBA8, rows top-down.
  static void read_pixels(int w, int h, std::vector<uint8_t>* rgba);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace icedem::render
