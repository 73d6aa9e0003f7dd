#include "common/run_setup.h"

#include "scene/memory_estimate.h"

namespace icedem::app {

std::unique_ptr<RunSetup> make_run_setup(const Params& params) {
  auto s = std::make_unique<RunSetup>();
  s->params = params;
  try {
    validate(s->params);
    // The ice by its measured properties: the bond parameters that reproduce them.
    try {
      s->material = derive_material(s->params);
    } catch (const CalibrationError& e) {
      throw SetupError("key '" + e.key + "': " + e.what());
    }
    // Refuse a scene that cannot fit before anything is allocated.
    if (const std::string m = check_memory(s->params, available_memory_bytes()); !m.empty())
      throw SetupError(m);
    if (s->params.ship.enabled) s->hull = load_mesh(hull_path(s->params));
    s->sim = std::make_unique<Simulation>(s->params, s->params.ship.enabled ? &s->hull : nullptr);
  } catch (const SceneError& e) {
    throw SetupError(e.what());
  } catch (const MeshError& e) {
    throw SetupError("ship.hull: " + std::string(e.what()));
  } catch (const std::runtime_error& e) {
    throw SetupError(e.what());
  }
  return s;
}

Params material_params(const std::string& scene, const std::vector<std::string>& overrides,
                       MaterialDerivation* m) {
  try {
    Params p = load_scene(scene, overrides);
    *m = derive_material(p);
    return p;
  } catch (const SceneError& e) {
    throw SetupError(e.what());
  } catch (const CalibrationError& e) {
    throw SetupError("key '" + e.key + "': " + e.what());
  }
}

std::unique_ptr<RunSetup> make_run_setup(const std::string& scene,
                                         const std::vector<std::string>& overrides) {
  Params p;
  try {
    p = load_scene(scene, overrides);
  } catch (const SceneError& e) {
    throw SetupError(e.what());
  }
  return make_run_setup(p);
}

}  // namespace icedem::app
