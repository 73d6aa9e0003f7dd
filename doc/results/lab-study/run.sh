#!/usr/bin/env bash
# The virtual laboratory's committed study (issue 13): how the measured flexural strength and
# modulus of a bonded packing depend on resolution (h/d = 1 to 5) and on direction (x, 45 deg,
# y), and what each test costs. Writes resolution.csv, anisotropy.csv and cost.csv beside this
# script; README.md there gives the tables and what they show.
#
#   doc/results/lab-study/run.sh [path/to/icedem] [resolution|anisotropy|all]   (about 25 min on one core)
#
# Resolution: Table 2's scene (paper-straight-table2.toml, 0.6 m ice) with one fixed set of
# bond micro-parameters (those the calibration finds for one cubic layer: E_b 3.2 GPa,
# sigma_b = tau_b = 0.75 MPa), the particle diameter d = h / n for n = 1..5; three-point
# bending. Anisotropy: the paper scene's calibrated sea ice (paper-straight.toml: sigma_f
# 0.5 MPa, E 2 GPa, calibrated along x) cut along x, at 45 deg and along y; the random packing
# over twelve realisations (ice.seed + 0..11), as its calibration averages them.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
icedem="${1:-$root/build/app/icedem}"
mode="${2:-all}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
export ICEDEM_CACHE_DIR="$work/cache"  # a fresh calibration, measured here, not a cached one
cd "$root"

bond=(--set bond.modulus=3.2e9 --set bond.strength=0.75e6 --set bond.shear_strength=0.75e6)
if [ "$mode" != anisotropy ]; then
echo "packing,n_layers,h_over_d,particle_diameter_m,flexural_strength_pa,youngs_modulus_pa,particles,dt_s,wall_s" \
  >"$here/resolution.csv"
for packing in cubic hcp; do
  for n in 1 2 3 4 5; do
    d=$(python3 -c "print(0.6 / $n)")
    out="$work/res-$packing-$n"
    "$icedem" lab assets/scenes/paper-straight-table2.toml --test three-point-bending "${bond[@]}" \
      --set ice.packing=$packing --set ice.particle_diameter="$d" --out "$out" >/dev/null
    python3 - "$out/lab.json" "$packing" "$n" "$d" >>"$here/resolution.csv" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]},{sys.argv[3]},{sys.argv[3]},{float(sys.argv[4]):.4f},{j['flexural_strength']:.5g},"
      f"{j['youngs_modulus']:.5g},{j['particles']},{j['dt']:.4g},{j['wall_seconds']:.3g}")
EOF
    echo "resolution: $packing n=$n done"
  done
done
fi
[ "$mode" = resolution ] && exit 0

echo "packing,angle_deg,realisation,flexural_strength_pa,youngs_modulus_pa,particles,wall_s" >"$here/anisotropy.csv"
for packing in cubic hcp random; do
  seeds=0
  [ "$packing" = random ] && seeds="$(seq 0 11)"
  for angle in 0 45 90; do
    for s in $seeds; do
      out="$work/ani-$packing-$angle-$s"
      "$icedem" lab assets/scenes/paper-straight.toml --test three-point-bending --set ice.packing=$packing \
        --angle $angle --seed-offset "$s" --out "$out" >/dev/null
      python3 - "$out/lab.json" "$packing" "$angle" "$s" >>"$here/anisotropy.csv" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{j['flexural_strength']:.5g},{j['youngs_modulus']:.5g},"
      f"{j['particles']},{j['wall_seconds']:.3g}")
EOF
    done
    echo "anisotropy: $packing $angle deg done"
  done
  # What the calibration cost and found, from the first lab run's material block.
  python3 - "$work/ani-$packing-0-0/lab.json" "$packing" >>"$work/calibrations.txt" <<'EOF'
import json, sys
m = json.load(open(sys.argv[1]))["material"]
d = m["derived"]
print(f"{sys.argv[2]}: {len(m['rounds'])} rounds, {m['realisations']} realisation(s), {m['wall_seconds']:.1f} s: "
      f"bond.modulus {d['bond.modulus']:.4g} Pa, bond.strength {d['bond.strength']:.4g} Pa")
EOF
done
cp "$work/calibrations.txt" "$here/calibrations.txt"
echo "wrote $here/resolution.csv, anisotropy.csv, calibrations.txt"
