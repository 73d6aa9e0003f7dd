// The registry of scene keys: one row per key with its type, unit, meaning and the range it
// must lie in. Parsing, --set overrides, validation and the README table all read it.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "scene/scene.h"

#include "geometry/packing.h"
#include "ship/propulsion.h"

#include <toml++/toml.h>

namespace icedem {
namespace {

enum class Type { kNumber, kBool, kString };

// Allowed range of a number; open ends are exclusive (a thickness must be > 0).
struct Range {
  double lo = -INFINITY, hi = INFINITY;
  bool lo_open = false, hi_open = false;
  std::string text;  // e.g. "> 0"
};
Range positive() {
  return {0, INFINITY, true, false, "> 0"};
}
Range non_negative() {
  return {0, INFINITY, false, false, ">= 0"};
}
Range any() {
  return {-INFINITY, INFINITY, false, false, "any value"};
}
Range unit_open_closed() {
  return {0, 1, true, false, "in (0, 1]"};
}
Range unit_closed_open() {
  return {0, 1, false, true, "in [0, 1)"};
}

struct Key {
  std::string name;
  Type type;
  std::string unit;
  std::string description;
  Range range;
  std::function<void*(Params&)> field;
};

#define NUM(k, member, u, r, d)                                             \
  Key {                                                                     \
    k, Type::kNumber, u, d, r, [](Params& p) -> void* { return &p.member; } \
  }
#define BOOL(k, member, d)                                                      \
  Key {                                                                         \
    k, Type::kBool, "-", d, any(), [](Params& p) -> void* { return &p.member; } \
  }
#define STR(k, member, d)                                                         \
  Key {                                                                           \
    k, Type::kString, "-", d, any(), [](Params& p) -> void* { return &p.member; } \
  }

const std::vector<Key>& keys() {
  static const std::vector<Key> k = {
      NUM("ice.length", ice.length, "m", positive(), "ice cover length along x (Table 2)"),
      NUM("ice.width", ice.width, "m", positive(), "ice cover width along y (Table 2)"),
      NUM("ice.thickness", ice.thickness, "m", positive(), "level ice thickness h_i (Table 2)"),
      NUM("ice.particle_diameter", ice.particle_diameter, "m", positive(),
          "sphere diameter requested; the lattice uses h / round(h / d) so whole layers fill h"),
      NUM("ice.layers", ice.layers, "-", non_negative(),
          "whole layers of h / layers spheres through the thickness; 0 = round(h / "
          "particle_diameter)"),
      NUM("ice.density", ice.density, "kg/m^3", positive(), "sea ice density (Table 2)"),
      NUM("ice.start_x", ice.start_x, "m", any(), "x of the cover's near edge"),
      NUM("ice.spacing_ratio", ice.spacing_ratio, "-", unit_open_closed(),
          "lattice spacing over sphere diameter; below 1 the spheres start overlapping (stress "
          "tests)"),
      NUM("ice.mass_ratio", ice.mass_ratio, "-", positive(),
          "every other sphere (checkerboard) has this times the density: mass contrast between "
          "neighbours"),
      STR("ice.packing", ice.packing,
          "cubic (simple cubic lattice), hcp (hexagonal close packing) or random (one layer of "
          "polydisperse spheres, random in plane)"),
      NUM("ice.radius_spread", ice.radius_spread, "-", unit_closed_open(),
          "random packing: radii uniform in r_mean (1 +- radius_spread)"),
      NUM("ice.seed", ice.seed, "-", non_negative(),
          "random packing: the realisation (a whole number)"),
      NUM("ice.flexural_strength", ice.flexural_strength, "Pa", non_negative(),
          "measured flexural strength sigma_f (three-point bending); 0 = not given. Given, the run "
          "calibrates bond.strength"),
      NUM("ice.youngs_modulus", ice.youngs_modulus, "Pa", non_negative(),
          "measured Young's modulus E (bending); 0 = not given. Given, the run calibrates "
          "bond.modulus and sets contact.kn, wall.kn = E d"),
      NUM("ice.compressive_strength", ice.compressive_strength, "Pa", non_negative(),
          "measured uniaxial compressive strength in the plane; 0 = not given. Given, the run "
          "calibrates bond.shear_strength"),
      BOOL("bond.enabled", bond.enabled, "join lattice neighbours by parallel bonds"),
      NUM("bond.strength", bond.strength, "Pa", non_negative(),
          "tensile bond strength sigma_b^max of eq. [1] (Table 2)"),
      NUM("bond.shear_strength", bond.shear_strength, "Pa", non_negative(),
          "shear bond strength, the limit of eq. [2]"),
      NUM("bond.modulus", bond.modulus, "Pa", positive(),
          "bond Young's modulus E_b; normal stiffness k_n = E_b / L0 (Pa/m)"),
      NUM("bond.shear_ratio", bond.shear_ratio, "-", positive(), "bond k_s / k_n"),
      NUM("bond.radius_ratio", bond.radius_ratio, "-", unit_open_closed(),
          "lambda: bond radius over the smaller particle radius"),
      NUM("bond.softening", bond.softening, "-", positive(),
          "k2 / k1: slope of the softening branch over the loading slope (Fig. 1b)"),
      NUM("bond.damping", bond.damping, "-", unit_closed_open(),
          "viscous damping ratio of bond normal and shear motion"),
      BOOL("contact.enabled", contact.enabled, "free sphere-sphere contacts, eq. [3]-[6]"),
      NUM("contact.kn", contact.kn, "N/m", positive(), "normal contact stiffness K_n (Table 2)"),
      NUM("contact.ks_ratio", contact.ks_ratio, "-", positive(), "K_s / K_n (seed: 0.5)"),
      NUM("contact.friction", contact.friction, "-", non_negative(),
          "particle-particle friction mu_pp (Table 2)"),
      NUM("contact.restitution", contact.restitution, "-", unit_open_closed(),
          "particle-particle restitution e_pp, eq. [6] (Table 2)"),
      BOOL("contact.clamp_normal", contact.clamp_normal,
           "clamp the normal force of eq. [3] at zero, so a separating pair never attracts"),
      NUM("wall.kn", wall.kn, "N/m", positive(), "normal stiffness of sphere-hull contact"),
      NUM("wall.friction", wall.friction, "-", non_negative(),
          "wall-particle friction mu_wp (Table 2)"),
      NUM("wall.restitution", wall.restitution, "-", unit_open_closed(),
          "wall-particle restitution e_wp (Table 2)"),
      NUM("wall.crushing_strength", wall.crushing_strength, "Pa", non_negative(),
          "crushing of the ice at the hull: the contact's normal force is at most this times "
          "the area of the sphere cut by the hull's surface, and the overlap past it crushes "
          "the sphere; 0 = elastic contact (eq. [3]) alone"),
      BOOL("water.enabled", water.enabled, "buoyancy and drag of the water"),
      NUM("water.density", water.density, "kg/m^3", positive(), "sea water density"),
      NUM("water.level", water.level, "m", any(), "z of the free surface"),
      NUM("water.drag_coefficient", water.drag_coefficient, "-", non_negative(),
          "C_d on the submerged frontal area"),
      BOOL("water.drag_shielding", water.drag_shielding,
           "drag on the faces a sphere's bonded neighbours leave open, so that a piece's drag "
           "is its surface's (README \"Water drag on a piece\"); false: a lone sphere's drag on "
           "each"),
      NUM("water.rotational_drag", water.rotational_drag, "-", non_negative(),
          "C_r: drag torque -C_r rho_w r^5 |w| w on the submerged fraction"),
      NUM("water.current_x", water.current_x, "m/s", any(), "current velocity, x"),
      NUM("water.current_y", water.current_y, "m/s", any(), "current velocity, y"),
      NUM("water.kinematic_viscosity", water.kinematic_viscosity, "m^2/s", positive(),
          "the water's viscosity, for a free hull's open-water resistance (sea water at 0 C)"),
      BOOL("boundary.enabled", boundary.enabled,
           "resisting boundary on the far edge and both sides (Fig. 1a)"),
      NUM("boundary.width", boundary.width, "m", non_negative(),
          "band held by the boundary; 0 = the outermost particle row"),
      NUM("boundary.stiffness_ratio", boundary.stiffness_ratio, "-", non_negative(),
          "tether stiffness over one bond's axial stiffness"),
      NUM("boundary.damping_ratio", boundary.damping_ratio, "-", non_negative(),
          "tether damping over critical"),
      BOOL("boundary.vertical", boundary.vertical,
           "the boundary also holds the band's height (as the surrounding ice field does)"),
      BOOL("window.enabled", window.enabled,
           "the cover moves with a straight ship: level ice made ahead, pieces removed astern"),
      NUM("window.ahead", window.ahead, "m", positive(),
          "level ice kept ahead of the waterline stem (at least the band and 2 l_c, which the run "
          "checks)"),
      NUM("window.astern", window.astern, "m", non_negative(),
          "spheres further than this behind the waterline stern are removed"),
      NUM("window.strip", window.strip, "m", positive(),
          "length of level ice added at the front at once"),
      BOOL("ship.enabled", ship.enabled, "a hull in the scene"),
      STR("ship.hull", ship.hull, "hull mesh (OBJ, STL, PLY), relative to the scene file"),
      NUM("ship.draft", ship.draft, "m", any(),
          "keel depth below the water line (Table 1); < 0 holds the keel above it (an indenter)"),
      NUM("ship.speed", ship.speed, "m/s", non_negative(), "ship speed (Table 2)"),
      NUM("ship.turn_radius", ship.turn_radius, "m", any(),
          "0 = straight; > 0 turns to port on this radius, < 0 to starboard (a free hull's "
          "autopilot turns its heading at U / R, so G runs on this circle)"),
      NUM("ship.start_gap", ship.start_gap, "m", any(),
          "open water between the waterline stem and the ice edge at t = 0 (< 0 starts inside)"),
      NUM("ship.y_offset", ship.y_offset, "m", any(), "lateral offset of the track"),
      NUM("ship.heave_speed", ship.heave_speed, "m/s", any(),
          "vertical speed of the hull, + up: an indenter pressed into the ice (three-point "
          "bending)"),
      STR("ship.motion", ship.motion,
          "kinematic (on its path at ship.speed) or free (a rigid body in six degrees of freedom "
          "under buoyancy, thrust, water and ice; it starts at ship.speed; README \"The ship as a "
          "body\")"),
      NUM("ship.mass", ship.mass, "kg", non_negative(),
          "free hull: its mass; 0 = the displacement at ship.draft"),
      NUM("ship.cg_ahead_of_cb", ship.cg_ahead_of_cb, "m", any(),
          "free hull: centre of gravity ahead of the centre of buoyancy at the draft its mass "
          "floats at; 0 = above it (the hull floats level), > 0 trims it by the bow"),
      NUM("ship.cg_z", ship.cg_z, "m", non_negative(),
          "free hull: centre of gravity above the keel; 0 = at the water line its mass floats "
          "at (a centre of gravity on the keel is no ship)"),
      NUM("ship.gyradius_roll", ship.gyradius_roll, "-", positive(),
          "free hull: roll radius of gyration over the waterline beam"),
      NUM("ship.gyradius_pitch", ship.gyradius_pitch, "-", positive(),
          "free hull: pitch radius of gyration over the waterline length"),
      NUM("ship.gyradius_yaw", ship.gyradius_yaw, "-", positive(),
          "free hull: yaw radius of gyration over the waterline length"),
      NUM("ship.heave_damping", ship.heave_damping, "-", non_negative(),
          "free hull: linear heave damping, fraction of critical"),
      NUM("ship.pitch_damping", ship.pitch_damping, "-", non_negative(),
          "free hull: linear pitch damping, fraction of critical"),
      NUM("ship.roll_damping", ship.roll_damping, "-", non_negative(),
          "free hull: linear roll damping, fraction of critical"),
      NUM("ship.thrust", ship.thrust, "N", non_negative(),
          "free hull: constant thrust; 0 with no power = the thrust that holds ship.speed in "
          "open water"),
      NUM("ship.power", ship.power, "W", non_negative(),
          "free hull: delivered power; thrust = eta P / v, capped at the bollard pull"),
      NUM("ship.propulsive_efficiency", ship.propulsive_efficiency, "-", unit_open_closed(),
          "free hull: eta_D, thrust power over delivered power"),
      NUM("ship.bollard_pull", ship.bollard_pull, "N", non_negative(),
          "free hull: thrust at rest; 0 = 0.78 (P D)^(2/3) kN (P in kW, D in m; Finnish-Swedish "
          "ice class rules, one open propeller)"),
      STR("ship.thrust_table", ship.thrust_table,
          "free hull: thrust against speed, \"v:T, v:T, ...\" (m/s : N), linear between the "
          "entries and held beyond them; empty = not this mode"),
      STR("ship.thrust_schedule", ship.thrust_schedule,
          "free hull: a scripted thrust, \"t:T, t:T, ...\" (s : N, negative astern), each held "
          "from its time to the next; none before the first; empty = not this mode"),
      NUM("ship.propeller_diameter", ship.propeller_diameter, "m", positive(),
          "free hull: D of the bollard-pull estimate"),
      NUM("ship.form_factor", ship.form_factor, "-", non_negative(),
          "free hull: k of the open-water resistance (1 + k) C_F(ITTC 1957) rho S v^2 / 2"),
      NUM("ship.heading_period", ship.heading_period, "s", positive(),
          "free hull: natural period of the autopilot's critically damped hold on the heading"),
      NUM("run.duration", run.duration, "s", positive(),
          "simulated time; derived from run.travel when that is set"),
      NUM("run.travel", run.travel, "m", non_negative(),
          "distance the ship travels over the run: > 0 sets run.duration = run.travel / "
          "ship.speed (a kinematic hull), so every case of a speed sweep covers the same "
          "track; 0 = run.duration is given"),
      NUM("run.dt", run.dt, "s", non_negative(), "time step; 0 = automatic"),
      NUM("run.dt_safety", run.dt_safety, "-", unit_open_closed(),
          "automatic step as a fraction of the stable limit"),
      NUM("run.output_interval", run.output_interval, "s", positive(),
          "interval of forces.csv rows (each row is the mean over its interval)"),
      NUM("run.checkpoint_interval", run.checkpoint_interval, "s", non_negative(),
          "simulated time between checkpoints (checkpoint.bin); 0 = none by simulated time"),
      NUM("run.checkpoint_wall_interval", run.checkpoint_wall_interval, "s", non_negative(),
          "wall-clock time between checkpoints, so a killed run resumes from at most this far "
          "back; 0 = none by wall clock"),
      NUM("run.gravity", run.gravity, "m/s^2", non_negative(), "gravitational acceleration"),
      NUM("run.speed_limit", run.speed_limit, "m/s", positive(),
          "a particle faster than this stops the run as diverged"),
      BOOL("run.unprotected", run.unprotected,
           "allow run.dt above the stable limit and skip divergence checks (for tests)"),
      BOOL("run.sleep", run.sleep,
           "sleeping ice: spheres at rest far from the hull and from any crack skip their force "
           "work until a wave, a contact, a push or a break reaches them (scenes with a ship)"),
      NUM("run.sleep_speed", run.sleep_speed, "m/s", positive(),
          "sleeping ice: below this speed a sphere is at rest, and below m v_s / 0.2 s its "
          "force; a neighbour faster than it, or a force past that bound, wakes a sleeping one"),
  };
  return k;
}
#undef NUM
#undef BOOL
#undef STR

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] =
          std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1] ? 1 : 0)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

const Key* find_key(const std::string& name) {
  for (const auto& k : keys())
    if (k.name == name) return &k;
  return nullptr;
}

std::string unknown_key_message(const std::string& where, const std::string& raw) {
  // A key longer than any real one gets no suggestion (the edit distance would be slow).
  const std::string name = raw.size() > 80 ? raw.substr(0, 80) + "..." : raw;
  if (raw.size() > 80)
    return where + "unknown key '" + name + "' (icedem scene keys lists them all)";
  const Key* best = nullptr;
  size_t best_d = SIZE_MAX;
  for (const auto& k : keys()) {
    size_t d = edit_distance(name, k.name);
    // Also match the last part alone ("thickness" -> "ice.thickness").
    auto dot = k.name.find('.');
    if (dot != std::string::npos) d = std::min(d, edit_distance(name, k.name.substr(dot + 1)) + 1);
    if (d < best_d) best_d = d, best = &k;
  }
  std::string msg = where + "unknown key '" + name + "'";
  if (best && best_d <= std::max<size_t>(3, name.size() / 3))
    msg += "; did you mean '" + best->name + "'?";
  msg += " (icedem scene keys lists them all)";
  return msg;
}

std::string type_name(Type t) {
  switch (t) {
    case Type::kNumber:
      return "a number";
    case Type::kBool:
      return "true or false";
    case Type::kString:
      return "a string";
  }
  return "";
}

// Stores a TOML node into the key's field; `where` prefixes error messages.
void assign(Params& p, const Key& k, const toml::node& node, const std::string& where) {
  void* f = k.field(p);
  if (!p.was_given(k.name)) p.given.push_back(k.name);
  switch (k.type) {
    case Type::kNumber:
      if (auto v = node.value<double>(); v && (node.is_integer() || node.is_floating_point())) {
        *static_cast<double*>(f) = *v;
        return;
      }
      break;
    case Type::kBool:
      if (node.is_boolean()) {
        *static_cast<bool*>(f) = *node.value<bool>();
        return;
      }
      break;
    case Type::kString:
      if (node.is_string()) {
        *static_cast<std::string*>(f) = *node.value<std::string>();
        return;
      }
      break;
  }
  throw SceneError(where + "key '" + k.name + "' expects " + type_name(k.type) + " (" + k.unit +
                   ")");
}

std::string where_of(const std::string& file, const toml::source_region& src) {
  std::ostringstream o;
  o << file << ":" << src.begin.line << ":" << src.begin.column << ": ";
  return o.str();
}

// Walks the tables of a parsed document, assigning every leaf key.
void walk(Params& p, const toml::table& t, const std::string& prefix, const std::string& file) {
  for (const auto& [key, node] : t) {
    const std::string name =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    const std::string where = where_of(file, node.source());
    if (const auto* sub = node.as_table()) {
      walk(p, *sub, name, file);
      continue;
    }
    const Key* k = find_key(name);
    if (!k) throw SceneError(unknown_key_message(where, name));
    assign(p, *k, node, where);
  }
}

// Shortest text that reads back as the same double.
std::string format_number(double v) {
  std::string s;
  for (int prec = 6; prec <= 17; ++prec) {
    std::ostringstream o;
    o.precision(prec);
    o << v;
    s = o.str();
    if (std::strtod(s.c_str(), nullptr) == v) break;
  }
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

Params load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  Params p;
  if (std::filesystem::is_directory(path))
    throw SceneError(path + ": is a folder, not a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw SceneError(path + ": cannot read the scene file");
  const std::string text = buf.str();
  if (text.size() > (1u << 20)) throw SceneError(path + ": scene file larger than 1 MiB");
  toml::table doc;
  try {
    doc = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream o;
    o << path << ":" << e.source().begin.line << ":" << e.source().begin.column
      << ": malformed TOML: " << e.description();
    throw SceneError(o.str());
  }
  walk(p, doc, "", path);
  p.scene_dir = std::filesystem::absolute(std::filesystem::path(path)).parent_path().string();
  for (const auto& a : overrides) apply_override(p, a);
  try {
    // run.travel fixes the duration of a kinematic hull's run (validate refuses the rest).
    if (p.run.travel > 0 && p.ship.enabled && p.ship.motion == "kinematic" && p.ship.speed > 0 &&
        !p.was_given("run.duration")) {
      p.run.duration = p.run.travel / p.ship.speed;
      if (std::find(p.derived.begin(), p.derived.end(), "run.duration") == p.derived.end())
        p.derived.push_back("run.duration");
    }
    validate(p);
  } catch (const SceneError& e) {
    // Say where the offending value came from: the last --set of that key, or its line in
    // the file, or the file as a whole when the key kept its default.
    std::string where = path + ": ";
    if (!e.key.empty()) {
      if (const toml::node* n = doc.at_path(e.key).node()) where = where_of(path, n->source());
      for (const auto& a : overrides)
        if (a.rfind(e.key + "=", 0) == 0) where = path + ": --set " + a + ": ";
    }
    throw SceneError(where + e.what(), e.key);
  }
  return p;
}

void apply_override(Params& p, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set " + assignment + ": expected KEY=VALUE");
  const std::string name = assignment.substr(0, eq);
  std::string value = assignment.substr(eq + 1);
  const Key* k = find_key(name);
  if (!k) throw SceneError(unknown_key_message("--set: ", name));
  // A bare word for a string key is taken as the string itself.
  if (k->type == Type::kString && (value.empty() || value.front() != '"')) {
    std::string quoted = "\"";
    for (char c : value) {
      if (c == '"' || c == '\\') quoted += '\\';
      quoted += c;
    }
    value = quoted + "\"";
  }
  toml::table doc;
  try {
    doc = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    throw SceneError("--set " + name + "=" + assignment.substr(eq + 1) + ": expects " +
                     type_name(k->type) + " (" + k->unit + ")");
  }
  assign(p, *k, *doc.get("v"), "--set: ");
  // run.duration and run.travel both fix the run's length: a --set of one replaces the other,
  // wherever that came from (a scene file gives at most one of them, see validate).
  const auto forget = [&p](const char* key) {
    p.given.erase(std::remove(p.given.begin(), p.given.end(), key), p.given.end());
  };
  if (name == "run.travel") forget("run.duration");
  if (name == "run.duration") {
    p.run.travel = 0.0;
    forget("run.travel");
  }
}

void validate(const Params& p) {
  Params copy = p;
  for (const auto& k : keys()) {
    if (k.type != Type::kNumber) continue;
    const double v = *static_cast<double*>(k.field(copy));
    const Range& r = k.range;
    const bool ok = std::isfinite(v) && (r.lo_open ? v > r.lo : v >= r.lo) &&
                    (r.hi_open ? v < r.hi : v <= r.hi);
    if (!ok)
      throw SceneError("key '" + k.name + "' = " + format_number(v) +
                           " is not physical: expected " + r.text + " (" + k.unit + ")",
                       k.name);
  }
  if (p.ice.layers != std::floor(p.ice.layers) || p.ice.layers > 1e6)
    throw SceneError("key 'ice.layers' = " + format_number(p.ice.layers) +
                         " is not physical: expected a whole number of layers, 0 (from "
                         "ice.particle_diameter) to 1e6",
                     "ice.layers");
  PackingType packing;
  if (!parse_packing(p.ice.packing, &packing))
    throw SceneError("key 'ice.packing' = \"" + p.ice.packing + "\": expected cubic, hcp or random",
                     "ice.packing");
  if (packing == PackingType::kRandom && p.ice.layers > 1)
    throw SceneError("key 'ice.layers' = " + format_number(p.ice.layers) +
                         ": a random packing is one layer through the thickness (ice.packing = "
                         "random: set ice.layers = 1 or 0)",
                     "ice.layers");
  if (p.ice.seed != std::floor(p.ice.seed) || p.ice.seed > 9007199254740992.0)
    throw SceneError("key 'ice.seed' = " + format_number(p.ice.seed) +
                         ": expected a whole number from 0 to 2^53",
                     "ice.seed");
  // A measured property and the micro-parameter it determines cannot both be given.
  const struct {
    const char* property;
    double value;
    const char* key;
  } determines[] = {
      {"ice.flexural_strength", p.ice.flexural_strength, "bond.strength"},
      {"ice.youngs_modulus", p.ice.youngs_modulus, "bond.modulus"},
      {"ice.compressive_strength", p.ice.compressive_strength, "bond.shear_strength"}};
  for (const auto& d : determines)
    if (d.value > 0 && p.was_given(d.key))
      throw SceneError(std::string("keys '") + d.property + "' and '" + d.key +
                           "' are both set: " + d.property + " determines " + d.key +
                           " by calibration; give one of them",
                       d.key);
  if (p.ice.particle_diameter > p.ice.length || p.ice.particle_diameter > p.ice.width)
    throw SceneError("key 'ice.particle_diameter' = " + format_number(p.ice.particle_diameter) +
                         " is larger than the ice cover (ice.length, ice.width)",
                     "ice.particle_diameter");
  if (p.run.travel > 0 && p.was_given("run.duration"))
    throw SceneError(
        "keys 'run.travel' and 'run.duration' are both set: run.travel determines "
        "run.duration (run.travel / ship.speed); give one of them",
        "run.travel");
  if (p.run.travel > 0 && (!p.ship.enabled || p.ship.motion != "kinematic"))
    throw SceneError(std::string("key 'run.travel' = ") + format_number(p.run.travel) +
                         (p.ship.enabled ? " with ship.motion = \"free\": a free hull's speed "
                                           "is its own, so its travel cannot fix the duration; "
                                           "give run.duration"
                                         : " with ship.enabled = false: there is no ship to "
                                           "travel; give run.duration"),
                     "run.travel");
  if (p.run.travel > 0 && !(p.ship.speed > 0))
    throw SceneError("key 'run.travel' = " + format_number(p.run.travel) +
                         " with ship.speed = 0: the ship does not travel; give run.duration",
                     "run.travel");
  if (p.run.output_interval > p.run.duration)
    throw SceneError("key 'run.output_interval' is longer than run.duration",
                     "run.output_interval");
  if (p.ship.enabled && p.ship.hull.empty())
    throw SceneError("key 'ship.hull' is empty", "ship.hull");
  if (p.ship.motion != "kinematic" && p.ship.motion != "free")
    throw SceneError("key 'ship.motion' = \"" + p.ship.motion + "\": expected kinematic or free",
                     "ship.motion");
  // One propulsion at most: ship.thrust, ship.power, ship.thrust_table or ship.thrust_schedule.
  {
    const char* given[4];
    int n = 0;
    if (p.ship.thrust > 0) given[n++] = "ship.thrust";
    if (p.ship.power > 0) given[n++] = "ship.power";
    if (!p.ship.thrust_table.empty()) given[n++] = "ship.thrust_table";
    if (!p.ship.thrust_schedule.empty()) given[n++] = "ship.thrust_schedule";
    if (n > 1)
      throw SceneError(std::string("keys '") + given[0] + "' and '" + given[1] +
                           "' are both set: give one propulsion",
                       given[1]);
    for (const auto& [key, text] :
         {std::pair<const char*, const std::string&>{"ship.thrust_table", p.ship.thrust_table},
          {"ship.thrust_schedule", p.ship.thrust_schedule}}) {
      if (text.empty()) continue;
      std::vector<double> x, y;
      const std::string why = parse_pairs(text, &x, &y);
      if (!why.empty())
        throw SceneError(std::string("key '") + key + "' = \"" + text + "\": " + why, key);
    }
  }
  if (p.window.enabled && !p.ship.enabled)
    throw SceneError(
        "key 'window.enabled' = true with ship.enabled = false: the window moves with the ship",
        "window.enabled");
  if (p.window.enabled && p.ship.turn_radius != 0)
    throw SceneError(
        "key 'window.enabled' = true with ship.turn_radius = " + format_number(p.ship.turn_radius) +
            " m: the moving window follows a straight track; a turning run uses "
            "the travel its cover allows (set window.enabled = false)",
        "window.enabled");
  if (p.window.enabled && !(p.window.strip < p.ice.length))
    throw SceneError("key 'window.strip' = " + format_number(p.window.strip) +
                         " m: expected less than ice.length (" + format_number(p.ice.length) +
                         " m), the period of the cover the strips are cut from",
                     "window.strip");
  if (p.ship.motion == "free" && p.ship.heave_speed != 0)
    throw SceneError("key 'ship.heave_speed' = " + format_number(p.ship.heave_speed) +
                         " with ship.motion = \"free\": a free hull heaves by its own forces",
                     "ship.heave_speed");
}

std::string hull_path(const Params& p) {
  std::filesystem::path h(p.ship.hull);
  if (h.is_relative()) h = std::filesystem::path(p.scene_dir) / h;
  return h.lexically_normal().string();
}

std::vector<KeyInfo> key_table() {
  std::vector<KeyInfo> out;
  Params def;
  for (const auto& k : keys())
    out.push_back({k.name, type_name(k.type), k.unit, key_value(def, k.name), k.description});
  return out;
}

std::string key_value(const Params& p, const std::string& name) {
  const Key* k = find_key(name);
  if (!k) throw SceneError(unknown_key_message("", name));
  Params copy = p;
  void* f = k->field(copy);
  switch (k->type) {
    case Type::kNumber:
      return format_number(*static_cast<double*>(f));
    case Type::kBool:
      return *static_cast<bool*>(f) ? "true" : "false";
    case Type::kString: {
      std::string s = "\"";
      for (char c : *static_cast<std::string*>(f)) {
        if (c == '"' || c == '\\') s += '\\';
        s += c;
      }
      return s + "\"";
    }
  }
  return "";
}

std::string to_toml(const Params& p) {
  std::string out, section;
  for (const auto& k : keys()) {
    const auto dot = k.name.find('.');
    const std::string sec = k.name.substr(0, dot);
    if (sec != section) {
      out += (section.empty() ? "[" : "\n[") + sec + "]\n";
      section = sec;
    }
    std::string value = key_value(p, k.name);
    if (k.name == "ship.hull")
      value = key_value(
          [&] {
            Params q = p;
            q.ship.hull = hull_path(p);
            return q;
          }(),
          k.name);
    const bool derived = std::find(p.derived.begin(), p.derived.end(), k.name) != p.derived.end();
    out +=
        (derived ? "# " : "") + k.name.substr(dot + 1) + " = " + value +
        (!derived                   ? "\n"
         : k.name == "run.duration" ? "  # derived by the run (run.travel / ship.speed), not set\n"
                                    : "  # derived by the run (calibration), not set\n");
  }
  return out;
}

}  // namespace icedem
