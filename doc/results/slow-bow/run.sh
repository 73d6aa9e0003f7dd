#!/bin/sh
# The 5-knot thickness series' scene at h = 0.8 m on a 30 m cover, the bow driven 5 m into the
# level ice at four speeds (run.travel = 6 m from 1 m off the edge), and the plan view of where
# bonds broke (breaks.png). From the top of a clone, after the build:
#   sh doc/results/slow-bow/run.sh   (about 10 min on one core, most of it the 0.1 m/s case)
set -e
for v in 0.1 0.3 1.0 2.572; do
  build/app/icedem run assets/scenes/thickness-series-5kn.toml --set ice.thickness=0.8 \
    --set ship.speed=$v --set run.travel=6 --set ice.length=30 --threads 1 --quiet \
    --out out/slowseries-v$v
  cp out/slowseries-v$v/summary.json doc/results/slow-bow/summary-v$v.json
  cp out/slowseries-v$v/breaks.csv doc/results/slow-bow/breaks-v$v.csv
done
python3 doc/results/slow-bow/plot_breaks.py doc/results/slow-bow/breaks.png \
  "v 0.1 m/s=out/slowseries-v0.1" "v 0.3 m/s=out/slowseries-v0.3" \
  "v 1.0 m/s=out/slowseries-v1.0" "v 2.572 m/s=out/slowseries-v2.572"
