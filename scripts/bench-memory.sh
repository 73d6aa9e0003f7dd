#!/usr/bin/env bash
# Memory per sphere of each packing (issue 15 item 4): the paper scene
# (assets/scenes/paper-straight.toml, one layer of 0.6 m spheres, calibrated sea ice) built on
# two covers, 300 m x 100 m and 600 m x 200 m, and stepped a few steps; the peak resident set
# of each run comes from /usr/bin/time. The marginal figure, the difference of the peaks over
# the difference of the sphere counts, leaves out what does not grow with the cover: the
# process's libraries, the hull mesh, the calibration's specimens.
#
#   scripts/bench-memory.sh | tee bench/results/memory-packings-DATE.txt
set -euo pipefail
cd "$(dirname "$0")/.."
icedem=${ICEDEM:-build/app/icedem}
[ -x "$icedem" ] || { echo "bench-memory: no $icedem (build first)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench-memory: /usr/bin/time is not installed (Debian package time)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "# peak memory per sphere by packing, $(nproc) cores, $(date -u +%F), $(git rev-parse --short HEAD 2> /dev/null || echo '?')"
printf '%-8s %10s %10s %10s %10s %12s %14s\n' packing cover spheres bonds bonds/sph peak_KiB "B/sphere(marg)"
for packing in cubic hcp random; do
  prev_n="" prev_m=""
  for cover in 300x100 600x200; do
    length=${cover%x*} width=${cover#*x}
    /usr/bin/time -f %M -o "$tmp/peak" "$icedem" run assets/scenes/paper-straight.toml \
      --set ice.packing=$packing --set ice.length=$length --set ice.width=$width \
      --set run.duration=0.0005 --set run.output_interval=0.0005 --out "$tmp/run" > "$tmp/log" 2>&1 \
      || { cat "$tmp/log" >&2; exit 1; }
    n=$(sed -nE 's/.*: ([0-9]+) particles in .*/\1/p' "$tmp/log" | head -1)
    b=$(sed -nE 's/.* ([0-9]+) bonds, dt.*/\1/p' "$tmp/log" | head -1)
    m=$(cat "$tmp/peak")
    marginal="-"
    [ -n "$prev_n" ] && marginal=$(awk -v m1="$prev_m" -v m2="$m" -v n1="$prev_n" -v n2="$n" 'BEGIN { printf "%.0f", (m2 - m1) * 1024 / (n2 - n1) }')
    printf '%-8s %10s %10s %10s %10.2f %12s %14s\n' $packing $cover $n $b "$(awk -v b="$b" -v n="$n" 'BEGIN { print b / n }')" $m "$marginal"
    prev_n=$n prev_m=$m
  done
done
