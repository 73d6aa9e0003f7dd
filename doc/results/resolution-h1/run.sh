#!/bin/sh
# Measured before stop 34 with a lone sphere's drag on every sphere: water.drag_shielding =
# false reproduces them (run-shield.sh runs the shielded drag, the default since).
# The bow's load against resolution through the thickness: the 5-knot thickness-series scene
# (the paper's hull at 2.572 m/s, an 80 m x 50 m cover, 20 s, the steady stage the bow in the
# ice) at h = 1.0 m, its ice given by its measured properties (sigma_f 0.5 MPa, E 2 GPa), which
# `icedem run` calibrates on each packing at its own resolution. One layer of random, cubic and
# hcp packing (d = h), and two layers of cubic (d = h / 2) and hcp (layer spacing h / 2). From the
# top of a clone, after the build (one thread each; the two-layer runs take about an hour each):
#   sh doc/results/resolution-h1/run.sh
set -e
out=out/res-h1
scene=assets/scenes/thickness-series-5kn.toml
mkdir -p "$out"
run() { name=$1; shift; build/app/icedem run "$scene" --set ice.thickness=1.0 --set water.drag_shielding=false "$@" --threads 1 --quiet --out "$out/$name"; }
run random-1
run cubic-1 --set ice.packing=cubic --set ice.layers=1
run hcp-1 --set ice.packing=hcp --set ice.layers=1
run cubic-2 --set ice.packing=cubic --set ice.layers=2
run hcp-2 --set ice.packing=hcp --set ice.layers=2
for r in random-1 cubic-1 hcp-1 cubic-2 hcp-2; do
  mkdir -p doc/results/resolution-h1/$r
  cp "$out/$r/summary.json" "$out/$r/forces.csv" doc/results/resolution-h1/$r/
done
python3 doc/results/resolution-h1/table.py random-1=$out/random-1 cubic-1=$out/cubic-1 hcp-1=$out/hcp-1 \
  cubic-2=$out/cubic-2 hcp-2=$out/hcp-2
# The third level: cubic on three layers, d = h / 3, 108 000 spheres (2.3 h on two threads,
# partly shared, stop 32 to 13.7 s and stop 33 from its checkpoint to the end).
build/app/icedem run "$scene" --set ice.thickness=1.0 --set water.drag_shielding=false --set ice.packing=cubic --set ice.layers=3 \
  --threads 2 --quiet --out "$out/cubic-3"
mkdir -p doc/results/resolution-h1/cubic-3
cp "$out/cubic-3/summary.json" "$out/cubic-3/forces.csv" doc/results/resolution-h1/cubic-3/
python3 doc/results/resolution-h1/table.py cubic-3=$out/cubic-3
python3 doc/results/slow-bow/plot_breaks.py --extent -5,55,-26,26,5 doc/results/resolution-h1/breaks.png \
  1=$out/random-1 1=$out/cubic-1 1=$out/hcp-1 2=$out/cubic-2 2=$out/hcp-2 3=$out/cubic-3
