// `icedem hull`: writes the parametric icebreaker hull (geometry/hull_generator.h) as OBJ,
// so anyone can make the default hull again or one with other dimensions.
#include <cstdio>

#include "cli/commands.h"
#include "common/args.h"
#include "geometry/hull_generator.h"
#include "ship/hydrostatics.h"

namespace icedem::cli {

int cmd_hull(int argc, char** argv) {
  app::Args args(
      "icedem hull",
      "icedem hull --out FILE.obj [--length L] [--beam B] [--depth H] [--draft T] [--stem-angle "
      "DEG] [--entrance-angle DEG] [--stern-run M --transom-beam M --transom-rise M] [--cell M]",
      "Generates a closed icebreaker hull with outward normals: wall sides, flat bottom, transom\n"
      "stern and a wedge bow of two planes set by the stem angle (from horizontal) and the\n"
      "waterline entrance half-angle. Origin on the centre line at the keel, midships; x forward,\n"
      "y to port, z up; metres. The defaults are the seed's Table 1 and validation.md's angles.\n"
      "A stern run narrows the beam and raises the bottom linearly over the aft body to the\n"
      "transom, to give a real ship's displacement at its length, beam and draft. It prints the\n"
      "displacement at the design draft in sea water (1025 kg/m^3) and the block coefficient\n"
      "V / (L_wl B T) on the waterline length.");
  HullSpec s;
  args.option("out", "FILE", "", "output OBJ file");
  args.option("length", "M", "160", "length L, stem at deck to transom (m)");
  args.option("beam", "M", "27", "beam B (m)");
  args.option("depth", "M", "14", "depth H, keel to deck (m)");
  args.option("draft", "M", "9", "design draft, recorded in the file's header (m)");
  args.option("stem-angle", "DEG", "30", "stem angle phi from horizontal (deg)");
  args.option("entrance-angle", "DEG", "30", "waterline entrance half-angle alpha (deg)");
  args.option("stern-run", "M", "0",
              "length of the aft body that narrows and rises to the transom (m; 0 = none)");
  args.option("transom-beam", "M", "0", "beam at the transom (m; 0 = the beam)");
  args.option("transom-rise", "M", "0", "height of the transom's lower edge above the keel (m)");
  args.option("cell", "M", "1.5", "target triangle edge length (m)");
  try {
    if (!args.parse(argc, argv)) return app::kExitOk;
    if (args.get("out").empty()) throw app::ArgError("icedem hull: --out FILE is required");
    s.length = args.number("length");
    s.beam = args.number("beam");
    s.depth = args.number("depth");
    s.draft = args.number("draft");
    s.stem_angle_deg = args.number("stem-angle");
    s.entrance_angle_deg = args.number("entrance-angle");
    s.stern_run = args.number("stern-run");
    s.transom_beam = args.number("transom-beam");
    s.transom_rise = args.number("transom-rise");
    s.cell = args.number("cell");
    const TriMesh m = generate_hull(s);
    char header[512];
    std::snprintf(
        header, sizeof header,
        "IceDEM parametric icebreaker hull (icedem hull)\nL = %g m, B = %g m, H = %g m, design "
        "draft %g m\n"
        "stem angle %g deg, entrance half-angle %g deg, cell %g m\n"
        "stern run %g m, transom beam %g m, transom rise %g m (0 = none)\n"
        "frame: origin keel/midships/centre line, x forward, y port, z up, metres\n%d triangles",
        s.length, s.beam, s.depth, s.draft, s.stem_angle_deg, s.entrance_angle_deg, s.cell,
        s.stern_run, s.transom_beam, s.transom_rise, m.size());
    write_obj(m, args.get("out"), header);
    std::printf("wrote %s: %d triangles, %zu vertices, volume %.1f m^3\n", args.get("out").c_str(),
                m.size(), m.vertices.size(), signed_volume(m));
    const WaterlineExtent w = waterline_extent(m, s.draft);
    const double l_wl = w.found ? w.x_max - w.x_min : 0;
    const Submerged sub = submerged(m, Mat3{}, Vec3{}, s.draft);
    std::printf(
        "at the design draft %g m: displacement %.1f t in sea water (%.1f m^3), waterline length "
        "%.2f m, block coefficient %.3f, wetted area %.0f m^2\n",
        s.draft, 1.025 * sub.volume, sub.volume, l_wl, sub.volume / (l_wl * s.beam * s.draft),
        sub.wetted_area);
  } catch (const app::ArgError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return app::kExitBadInput;
  } catch (const MeshError& e) {
    std::fprintf(stderr, "icedem hull: %s\n", e.what());
    return app::kExitBadInput;
  }
  return app::kExitOk;
}

}  // namespace icedem::cli
