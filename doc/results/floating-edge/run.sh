#!/bin/sh
# The floating-edge test on the 5-knot thickness series' material at h = 0.8 m (random layer of
# 0.8 m spheres calibrated to sigma_f 0.5 MPa, E 2 GPa): quasi-static and met at a speed, across
# the beam (line) and over one particle's width on a 20 m wide plate (patch), and the first
# break's distance from the load against Hetenyi's pi / (4 beta), and (line loads) against the
# continuum's Timoshenko beam under the same loading, rigid and crushing at 2 MPa as the hull's
# contact would (lab.json floating_edge.continuum, .continuum_crushing). From the top of a
# clone, after the build: sh doc/results/floating-edge/run.sh  (about 4 min on one core)
set -e
out=out/floating-edge
scene=assets/scenes/thickness-series-5kn.toml
mkdir -p "$out"
lab() {
  build/app/icedem lab "$scene" --set ice.thickness=0.8 --set wall.crushing_strength=2e6 \
    --test floating-edge "$@"
}
lab --out "$out/line-static" > /dev/null
lab --width 20 --loader-width 0.8 --out "$out/patch-static" > /dev/null
for v in 0.03 0.1 0.3 1 2.572; do
  lab --speed "$v" --out "$out/line-v$v" > /dev/null
  lab --width 20 --loader-width 0.8 --speed "$v" --out "$out/patch-v$v" > /dev/null
done
python3 - "$out" <<'PY' > doc/results/floating-edge/floating-edge.csv
import json, os, sys
out = sys.argv[1]
print("loader,speed_m_per_s,peak_force_n,first_break_m,crack_median_m,hetenyi_crack_m,bonds_broken,"
      "first_damage_m,first_damage_time_s,"
      "continuum_first_break_m,continuum_failure_load_n,continuum_time_s,"
      "crushing_first_break_m,crushing_failure_load_n,crushing_time_s")
def r(x, n=None):  # rounded, or blank where lab.json has null (not measured)
    return "" if x is None else round(x, n)
def beam(e, name):  # the continuum's first failure: distance (m) and load (N); blank for a patch
    c = e.get(name)
    if c is None:
        return ["", "", ""]
    return [r(c["first_break_distance_m"], 2), r(c["failure_load_n"]), r(c["break_time_s"], 4)]
def key(d):
    v = d.split("-v")[1] if "-v" in d else "0"
    return (d.split("-")[0], float(v))
for d in sorted(os.listdir(out), key=key):
    j = json.load(open(os.path.join(out, d, "lab.json")))
    e = j["floating_edge"]
    v = d.split("-v")[1] if "-v" in d else "quasi-static"
    print(",".join(str(x) for x in [d.split("-")[0], v, r(j["peak_force"]),
          r(e["first_break_distance_m"], 2), r(e["crack_distance_m"], 2),
          r(e["hetenyi"]["crack_distance_m"], 2), j["bonds_broken"],
          r(e["first_damage_distance_m"], 2), r(e["first_damage_time_s"], 4)] +
          beam(e, "continuum") +
          beam(e, "continuum_crushing")))
PY
cat doc/results/floating-edge/floating-edge.csv
