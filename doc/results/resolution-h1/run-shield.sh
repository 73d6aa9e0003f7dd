#!/bin/sh
# The resolution study with the drag shielded by bonds (water.drag_shielding, the default from
# stop 34: a piece's drag is its surface's, not the sum of its spheres' lone drags). The 70 m
# cover of run-w70.sh, one layer of random, cubic and hcp, two layers of cubic and hcp. From the
# top of a clone, after the build (the one-layer runs 2-6 min each on one thread, the two-layer
# ones about an hour):
#   sh doc/results/resolution-h1/run-shield.sh
set -e
out=out/res-h1
scene=assets/scenes/thickness-series-5kn.toml
mkdir -p "$out"
run() { name=$1; shift; ${ICEDEM:-build/app/icedem} run "$scene" --set ice.thickness=1.0 --set ice.width=70 "$@" --threads 1 --quiet --out "$out/$name"; }
run random-1-w70-sh
run cubic-1-w70-sh --set ice.packing=cubic --set ice.layers=1
run hcp-1-w70-sh --set ice.packing=hcp --set ice.layers=1
run cubic-2-w70-sh --set ice.packing=cubic --set ice.layers=2
run hcp-2-w70-sh --set ice.packing=hcp --set ice.layers=2
# The random layer's realisations 2 and 3, with the shielded drag and without (seed 1 without
# is run-w70.sh's random-1-w70): is the shielded seed 1's side jam the drag's, or the draw's?
for s in 2 3; do
  run random-1-w70-s$s-sh --set ice.seed=$s
  run random-1-w70-s$s --set ice.seed=$s --set water.drag_shielding=false
done
for r in random-1-w70-sh cubic-1-w70-sh hcp-1-w70-sh cubic-2-w70-sh hcp-2-w70-sh random-1-w70-s2-sh \
  random-1-w70-s2 random-1-w70-s3-sh random-1-w70-s3; do
  mkdir -p doc/results/resolution-h1/$r
  cp "$out/$r/summary.json" "$out/$r/forces.csv" "$out/$r/energy.csv" doc/results/resolution-h1/$r/
done
python3 doc/results/resolution-h1/table.py random-1-w70-sh=$out/random-1-w70-sh cubic-1-w70-sh=$out/cubic-1-w70-sh \
  hcp-1-w70-sh=$out/hcp-1-w70-sh cubic-2-w70-sh=$out/cubic-2-w70-sh hcp-2-w70-sh=$out/hcp-2-w70-sh \
  random-1-w70-s2-sh=$out/random-1-w70-s2-sh random-1-w70-s2=$out/random-1-w70-s2 \
  random-1-w70-s3-sh=$out/random-1-w70-s3-sh random-1-w70-s3=$out/random-1-w70-s3
