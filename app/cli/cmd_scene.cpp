// `icedem scene check SCENE` validates a scene and prints what follows from it;
// `icedem scene keys` prints every key with type, unit and default (the README's table).
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "common/args.h"
#include "common/run_setup.h"
#include "scene/memory_estimate.h"

namespace icedem::cli {

int cmd_scene(int argc, char** argv) {
  app::Args args(
      "icedem scene",
      "icedem scene check SCENE [--set KEY=VALUE]... | icedem scene keys [--markdown]",
      "check: validates SCENE, builds it, and prints particle and bond counts, the time step\n"
      "and the estimated run time. keys: lists every scene key with its unit and default.");
  args.positional("ACTION", "check or keys");
  args.positional("SCENE", "scene file (for check)", true);
  args.option("set", "KEY=VALUE", "", "override a scene key", true);
  args.flag("markdown", "print the key table as Markdown (keys)");
  try {
    if (!args.parse(argc, argv)) return app::kExitOk;
    const std::string action = args.get("ACTION");
    if (action == "keys") {
      const auto table = key_table();
      if (args.has("markdown")) {
        std::printf("| key | type | unit | default | meaning |\n|---|---|---|---|---|\n");
        for (const auto& k : table)
          std::printf("| `%s` | %s | %s | `%s` | %s |\n", k.key.c_str(), k.type.c_str(),
                      k.unit.c_str(), k.default_value.c_str(), k.description.c_str());
      } else {
        for (const auto& k : table)
          std::printf("%-26s %-8s %-14s %s\n    %s\n", k.key.c_str(), k.unit.c_str(),
                      k.default_value.c_str(), k.type.c_str(), k.description.c_str());
      }
      return app::kExitOk;
    }
    if (action != "check")
      throw app::ArgError("icedem scene: unknown action '" + action + "' (expected check or keys)");
    if (args.get("SCENE").empty())
      throw app::ArgError("icedem scene check: missing argument SCENE");
    auto setup = app::make_run_setup(args.get("SCENE"), args.all("set"));
    const Simulation& sim = *setup->sim;
    const Params& p = sim.params();
    const double steps = p.run.duration / sim.dt();
    std::printf("scene            %s\n", args.get("SCENE").c_str());
    std::printf("particles        %d (%d layer(s), diameter %.4g m, requested %.4g m)\n",
                sim.particles().size(), sim.layers(), sim.particle_diameter(),
                p.ice.particle_diameter);
    std::printf("bonds            %d\n", sim.bonds_total());
    std::printf("hull triangles   %d\n", p.ship.enabled ? setup->hull.size() : 0);
    std::printf(
        "time step        %.4g s (stable limit %.4g s: bonds %.4g s, contacts %.4g s, damping "
        "factor %.3f)\n",
        sim.dt(), sim.step_limit().limit, sim.step_limit().bond_limit,
        sim.step_limit().contact_limit, sim.step_limit().damping_factor);
    std::printf("steps            %.0f for %.4g s simulated\n", steps, p.run.duration);
    // 5e6 particle-steps per second on 2 cores is this machine's order of magnitude (bench/).
    std::printf("estimated time   %.0f s on one core at ~2e6 particle-steps/s (bench/results)\n",
                steps * sim.particles().size() / 2e6);
    std::printf("estimated memory %s\n", format_bytes(estimate_memory(p).bytes).c_str());
    if (p.ship.enabled)
      std::printf("ship             waterline stem at x = %.2f m (ship frame), bow length %.2f m\n",
                  sim.waterline_stem_x(), sim.bow_length());
  } catch (const app::ArgError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return app::kExitBadInput;
  } catch (const app::SetupError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return app::kExitBadInput;
  }
  return app::kExitOk;
}

}  // namespace icedem::cli
