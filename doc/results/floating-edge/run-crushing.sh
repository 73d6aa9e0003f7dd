#!/bin/sh
# The continuum's floating beam met at a bow's vertical speed, with the loader crushing as the
# hull's contact would (wall.crushing_strength), against the DEM's edge under its rigid loader:
# the ship scenes' material (one random layer of spheres of diameter h, sigma_f 0.5 MPa,
# E 2 GPa, 970 kg/m^3) at h = 0.6, 0.8 and 1.0 m, crushing strengths 1, 2 and 5 MPa, and the
# stem's downward speed v tan 30 deg at 1 m/s (0.577 m/s) and at 5 knots (1.485 m/s). Line loads
# across the standard beam. From the top of a clone, after the build:
#   sh doc/results/floating-edge/run-crushing.sh   (about 3 min on one core)
set -e
out=out/floating-edge-crushing
scene=assets/scenes/thickness-series-5kn.toml
mkdir -p "$out"
for h in 0.6 0.8 1.0; do
  for sc in 1e6 2e6 5e6; do
    for v in 0.577 1.485; do
      build/app/icedem lab "$scene" --set ice.thickness=$h --set wall.crushing_strength=$sc \
        --test floating-edge --speed $v --out "$out/h$h-sc$sc-v$v" > /dev/null
    done
  done
done
python3 - "$out" <<'PY' > doc/results/floating-edge/floating-edge-crushing.csv
import json, math, os, sys
out = sys.argv[1]
print("thickness_m,crushing_strength_pa,speed_m_per_s,l_c_m,dem_first_break_m,dem_first_damage_m,"
      "continuum_elastic_first_break_m,continuum_crushing_first_break_m,"
      "continuum_crushing_over_l_c,continuum_crushing_failure_load_n,continuum_crushing_time_s")
def r(x, n=None):  # rounded, or blank where lab.json has null (not measured)
    return "" if x is None else round(x, n)
rows = []
for d in os.listdir(out):
    j = json.load(open(os.path.join(out, d, "lab.json")))
    e = j["floating_edge"]
    h = j["specimen"]["thickness_m"]
    v = j["loading_rate_m_per_s"]
    c = e.get("continuum", {})
    k = e.get("continuum_crushing")
    if k is None:
        sys.exit("%s: lab.json has no continuum_crushing (did the beam not break?)" % d)
    # l_c = (E h^3 / (12 (1 - nu^2) rho_w g))^(1/4), E 2 GPa, nu 0.3 (validation.md)
    lc = (2e9 * h ** 3 / (12 * (1 - 0.09) * 1025 * 9.81)) ** 0.25
    rows.append((h, k["crushing_strength_pa"], v, round(lc, 2), r(e["first_break_distance_m"], 2),
                 r(e["first_damage_distance_m"], 2), r(c.get("first_break_distance_m"), 2),
                 r(k["first_break_distance_m"], 2), r(k["first_break_distance_m"] / lc, 3),
                 r(k["failure_load_n"]), r(k["break_time_s"], 4)))
for r in sorted(rows):
    print(",".join(str(x) for x in r))
PY
cat doc/results/floating-edge/floating-edge-crushing.csv
