#!/bin/sh
# Measured before stop 34 with a lone sphere's drag on every sphere: water.drag_shielding =
# false reproduces them (run-shield.sh runs the shielded drag, the default since).
# Is the water drag what rises with resolution? The drag on each sphere is 1/2 rho_w C_d pi r^2
# |u| u (model/water_model.h), so per unit of the cover's plan area it is n times one layer's on
# n cubic layers: the stacked spheres do not shield each other. One cubic layer on the 70 m cover
# with C_d = 0, 1.0 (two layers' drag per plan area) and 1.5 (three layers'), beside the
# default 0.5; then two cubic layers with one layer's drag per plan area (C_d 0.25). A
# diagnostic, not a calibration: C_d stays 0.5 in every scene. From the top of a clone, after
# the build (the one-layer runs about 2 min each on one thread, the two-layer one about 45 min):
#   sh doc/results/resolution-h1/run-drag.sh
set -e
out=out/res-h1
scene=assets/scenes/thickness-series-5kn.toml
for cd in 0 1.0 1.5; do
  ${ICEDEM:-build/app/icedem} run "$scene" --set ice.thickness=1.0 --set water.drag_shielding=false --set ice.width=70 --set ice.packing=cubic \
    --set ice.layers=1 --set water.drag_coefficient=$cd --threads 1 --quiet --out "$out/cubic-1-w70-cd$cd"
  mkdir -p doc/results/resolution-h1/cubic-1-w70-cd$cd
  cp "$out/cubic-1-w70-cd$cd/summary.json" "$out/cubic-1-w70-cd$cd/forces.csv" \
    "$out/cubic-1-w70-cd$cd/energy.csv" doc/results/resolution-h1/cubic-1-w70-cd$cd/
done
# And the direct check: two cubic layers with one layer's drag per plan area (C_d 0.25; about 45 min).
${ICEDEM:-build/app/icedem} run "$scene" --set ice.thickness=1.0 --set water.drag_shielding=false --set ice.width=70 --set ice.packing=cubic \
  --set ice.layers=2 --set water.drag_coefficient=0.25 --threads 1 --quiet --out "$out/cubic-2-w70-cd0.25"
mkdir -p doc/results/resolution-h1/cubic-2-w70-cd0.25
cp "$out/cubic-2-w70-cd0.25/summary.json" "$out/cubic-2-w70-cd0.25/forces.csv" \
  "$out/cubic-2-w70-cd0.25/energy.csv" doc/results/resolution-h1/cubic-2-w70-cd0.25/
python3 doc/results/resolution-h1/table.py cubic-1-w70=$out/cubic-1-w70 cubic-1-w70-cd0=$out/cubic-1-w70-cd0 \
  cubic-1-w70-cd1.0=$out/cubic-1-w70-cd1.0 cubic-1-w70-cd1.5=$out/cubic-1-w70-cd1.5 \
  cubic-2-w70=$out/cubic-2-w70 cubic-2-w70-cd0.25=$out/cubic-2-w70-cd0.25
