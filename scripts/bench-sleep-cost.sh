#!/usr/bin/env bash
# The cost of a run against the cover's area and the distance travelled, with sleeping ice
# (issue 15 items 2 and 3): the paper scene (assets/scenes/paper-straight.toml) on its own
# 150 m x 50 m cover, on one twice as long (300 m x 50 m) and on one twice as wide
# (150 m x 100 m), each for DURATION s with run.sleep_speed = SPEED, and the base cover with
# sleeping off. Per run: the spheres, the mean number awake per step (active_fraction times
# the spheres: the force work done, which does not depend on the machine), the wall time, and
# the awake spheres at a few stem travels (forces.csv's awake column).
#
#   scripts/bench-sleep-cost.sh SPEED DURATION THREADS | tee bench/results/sleep-cost-DATE.txt
set -euo pipefail
cd "$(dirname "$0")/.."
speed=${1:?usage: bench-sleep-cost.sh SPEED DURATION THREADS}
duration=${2:-8}
threads=${3:-2}
icedem=${ICEDEM:-build/app/icedem}
[ -x "$icedem" ] || { echo "bench-sleep-cost: no $icedem (build first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "# sleeping ice: cost against area and travel, paper-straight.toml, ${duration} s, run.sleep_speed = $speed m/s, $threads thread(s), $(nproc) cores, $(date -u +%F), $(git rev-parse --short HEAD 2> /dev/null || echo '?')"
printf '%-22s %8s %8s %12s %10s %8s  %s\n' case spheres steps awake_mean active wall_s "awake spheres at stem travel 0, 1, 2, 3 m"
run() {  # name, then --set arguments
  local name=$1
  shift
  "$icedem" run assets/scenes/paper-straight.toml --threads "$threads" --quiet \
    --set run.duration="$duration" --set run.checkpoint_interval=0 \
    --set run.checkpoint_wall_interval=0 "$@" --out "$tmp/$name" > "$tmp/$name.log" 2>&1 ||
    { cat "$tmp/$name.log" >&2; exit 1; }
  /usr/bin/python3 - "$tmp/$name" "$name" << 'PY'
import csv, json, sys
d, name = sys.argv[1], sys.argv[2]
j = json.load(open(d + "/summary.json"))
n = j["particles"]
rows = list(csv.DictReader(open(d + "/forces.csv")))
at = []
for s in (0, 1, 2, 3):
    r = next((r for r in rows if float(r["stem_travel"]) >= s), None)
    at.append("-" if r is None else "%d" % round(float(r["awake"]) * n))
print("%-22s %8d %8d %12.0f %10.3f %8.1f  %s" % (name, n, j["steps"], j["active_fraction"] * n,
      j["active_fraction"], j["wall_seconds"], " ".join(at)))
PY
}
run base-150x50 --set run.sleep_speed="$speed"
run long-300x50 --set run.sleep_speed="$speed" --set ice.length=300
run wide-150x100 --set run.sleep_speed="$speed" --set ice.width=100
run base-150x50-no-sleep --set run.sleep=false
