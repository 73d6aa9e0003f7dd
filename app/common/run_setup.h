// Loads a scene and its hull and builds the simulation, turning every kind of bad input
// into one error whose message names the file, key or problem. Shared by the commands.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "lab/material.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace icedem::app {

struct SetupError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunSetup {
  Params params;
  TriMesh hull;                 // empty when the scene has no ship
  MaterialDerivation material;  // the bond parameters derived from ice.* properties, if any
  std::unique_ptr<Simulation> sim;
};

// Throws SetupError (bad input: exit code 2).
std::unique_ptr<RunSetup> make_run_setup(const std::string& scene,
                                         const std::vector<std::string>& overrides);

// The same from already loaded parameters (the window's parameter panel).
std::unique_ptr<RunSetup> make_run_setup(const Params& params);

// A scene's parameters for the virtual laboratory: loaded, checked, and with the bond
// parameters derived from its measured properties (ice.*) when it gives any; no hull is read.
// Throws SetupError (bad input: exit code 2).
Params material_params(const std::string& scene, const std::vector<std::string>& overrides,
                       MaterialDerivation* m);

}  // namespace icedem::app
