#!/usr/bin/env bash
# A/B of two icedem binaries on the whole-hull stage of the moving window: each resumes the
# same checkpoint (a run of assets/scenes/whole-hull-window-5kn.toml, at its end, t = 100 s)
# for SECONDS more of simulated time on one thread pinned to core 0, the binaries in turn, and
# prints each run's step parts (s) from its summary.json. The two must give the same files.
#   scripts/ab-window-probe.sh OLD_BIN NEW_BIN RUN_DIR [ROUNDS=3] [SECONDS=0.4]
# RUN_DIR: the out folder of `icedem run assets/scenes/whole-hull-window-5kn.toml` (38 min).
set -euo pipefail
old=$1 new=$2 run=$3 rounds=${4:-3} seconds=${5:-0.4}
end=$(python3 -c "import json; print(json.load(open('$run/summary.json'))['t_end'] + $seconds)")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "# whole-hull window probe: resume $run for $seconds s on 1 thread, taskset -c 0, in turn"
echo "# old = $old, new = $new"
echo "round binary total_s bonds_s contacts_s hull_contact_s water_s integration_s"
for round in $(seq 1 "$rounds"); do
  for v in old new; do
    bin=${!v}
    rm -rf "$work/$v" && cp -r "$run" "$work/$v"
    taskset -c 0 "$bin" run --resume "$work/$v" --set run.duration="$end" --threads 1 > /dev/null 2>&1
    python3 - "$work/$v/summary.json" "$round" "$v" <<'E'
import json, sys
s = json.load(open(sys.argv[1]))["step_parts"]
sec = {k: v["seconds"] for k, v in s.items()}
print(sys.argv[2], sys.argv[3], "%.3f" % sum(sec.values()),
      *("%.3f" % sec.get(k, 0) for k in ("bonds", "contacts", "hull_contact", "water", "integration")))
E
  done
  for f in forces.csv breaks.csv energy.csv hull_loads.csv; do
    cmp -s "$work/old/$f" "$work/new/$f" || echo "# round $round: $f differs"
  done
done
