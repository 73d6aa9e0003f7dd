// A synthetic StateView for tests, the benchmark and the window without an engine: a
// rectangular sheet of bonded spheres and a wedge-bowed box hull at its near edge.
#pragma once
#include <cstdint>
#include <vector>

#include "view/state_copy.h"

namespace icedem::render {

struct SyntheticScene : StateCopy {
  // Sets a bond's damage, state and break time; refresh_particles() then updates its particles.
  void set_bond(int b, float damage, uint8_t state, double break_time);
  void refresh_particles();  // damage, broken, stress from the bonds
};

// nx x ny x layers spheres of radius r on a square lattice with x in [0, 2 r nx), y
// centred on 0, top at z = 0.1 r above the water (z = 0). Bonds join lattice neighbours.
// A hull of length `hull_length` has its stem at x = 0. With `damaged`, bonds near the
// stem are softening or broken and the hull triangles there carry pressure.
SyntheticScene make_synthetic(int nx, int ny, int layers, double r, double hull_length,
                              bool damaged);

}  // namespace icedem::render
