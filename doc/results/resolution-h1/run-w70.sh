#!/bin/sh
# Measured before stop 34 with a lone sphere's drag on every sphere: water.drag_shielding =
# false reproduces them (run-shield.sh runs the shielded drag, the default since).
# The resolution study again on a cover 70 m wide (ice.width = 70, the side bands 24 m from the
# hull's side instead of 14 m, about 2 l_c at h = 1.0 m), to take the two-layer runs' tearing
# at the side bands out of the comparison, and with energy.csv's dissipation by mechanism
# (summary.json steady_power_w). From the top of a clone, after the build (the one-layer runs
# take 3-10 min each on one thread, the two-layer ones about an hour):
#   sh doc/results/resolution-h1/run-w70.sh
set -e
out=out/res-h1
scene=assets/scenes/thickness-series-5kn.toml
mkdir -p "$out"
run() { name=$1; shift; build/app/icedem run "$scene" --set ice.thickness=1.0 --set water.drag_shielding=false --set ice.width=70 "$@" --threads 1 --quiet --out "$out/$name"; }
run random-1-w70
run cubic-1-w70 --set ice.packing=cubic --set ice.layers=1
run hcp-1-w70 --set ice.packing=hcp --set ice.layers=1
run cubic-2-w70 --set ice.packing=cubic --set ice.layers=2
run hcp-2-w70 --set ice.packing=hcp --set ice.layers=2
for r in random-1-w70 cubic-1-w70 hcp-1-w70 cubic-2-w70 hcp-2-w70; do
  mkdir -p doc/results/resolution-h1/$r
  cp "$out/$r/summary.json" "$out/$r/forces.csv" "$out/$r/energy.csv" doc/results/resolution-h1/$r/
done
python3 doc/results/resolution-h1/table.py random-1-w70=$out/random-1-w70 cubic-1-w70=$out/cubic-1-w70 \
  hcp-1-w70=$out/hcp-1-w70 cubic-2-w70=$out/cubic-2-w70 hcp-2-w70=$out/hcp-2-w70
