#!/bin/sh
# Does crushing at the hull curb the grinding that grows with resolution? One and two cubic
# layers on the 70 m cover with wall.crushing_strength = 2 MPa (README "Crushing at the hull"),
# the drag shielded (the default). From the top of a clone, after the build (one thread each:
# about 3 min and an hour):
#   sh doc/results/resolution-h1/run-crush.sh
set -e
out=out/res-h1
scene=assets/scenes/thickness-series-5kn.toml
mkdir -p "$out"
run() { name=$1; shift; ${ICEDEM:-build/app/icedem} run "$scene" --set ice.thickness=1.0 --set ice.width=70 --set ice.packing=cubic "$@" --set wall.crushing_strength=2e6 --threads 1 --quiet --out "$out/$name"; }
run cubic-1-w70-crush2e6 --set ice.layers=1
run cubic-2-w70-crush2e6 --set ice.layers=2
for r in cubic-1-w70-crush2e6 cubic-2-w70-crush2e6; do
  mkdir -p doc/results/resolution-h1/$r
  cp "$out/$r/summary.json" "$out/$r/forces.csv" "$out/$r/energy.csv" doc/results/resolution-h1/$r/
done
python3 doc/results/resolution-h1/table.py cubic-1-w70-sh=doc/results/resolution-h1/cubic-1-w70-sh \
  cubic-1-w70-crush2e6=$out/cubic-1-w70-crush2e6 cubic-2-w70-sh=doc/results/resolution-h1/cubic-2-w70-sh \
  cubic-2-w70-crush2e6=$out/cubic-2-w70-crush2e6
