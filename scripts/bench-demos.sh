#!/usr/bin/env bash
# How fast each teaching scene plays in the window (issue 15 item 5): every
# assets/scenes/demo-*.toml and the default quick.toml, in icedem-gui under Xvfb at 1280x720,
# asked to play at real time (--speed 1), for FRAMES frames (default 200), ROUNDS times
# (default 3). The rate of a round is the simulated time over the wall time of its frames
# (icedem-gui prints it); the table gives each scene's median over the rounds and the
# slowest round. The window's simulation thread takes all cores but one (one here, on 2
# cores) and the drawing the other, as a class would run it. The scene's own duration caps
# what a round can simulate: icedem-gui then gives the rate up to the frame that reached the
# end, and the scene is marked "(ran to its end)".
#
#   scripts/bench-demos.sh [FRAMES] [ROUNDS] | tee bench/results/demo-rates-DATE.txt
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-200}
rounds=${2:-3}
gui=${ICEDEM_GUI:-build/app/gui/icedem-gui}
[ -x "$gui" ] || { echo "bench-demos: no $gui (build the front end first)" >&2; exit 2; }
command -v xvfb-run > /dev/null || { echo "bench-demos: xvfb-run is not installed" >&2; exit 2; }
echo "# icedem-gui rates at --speed 1, $frames frames, $rounds rounds, $(nproc) cores, $(date -u +%F)"
echo "# $(git rev-parse --short HEAD 2> /dev/null || echo '?')$(git diff --quiet 2> /dev/null || echo ' (modified)')"
printf '%-32s %10s %10s %10s %s\n' scene median_x slowest_x ms_frame "rates of the rounds"
for scene in assets/scenes/demo-*.toml assets/scenes/quick.toml; do
  rates=() ms=() ended=""
  for ((r = 0; r < rounds; ++r)); do
    line=$(xvfb-run -a -s '-screen 0 1280x720x24' "$gui" "$scene" --frames "$frames" \
      --size 1280x720 --speed 1 --screenshot /tmp/bench-demos.png 2>&1 | grep ' frames in ' || true)
    [ -n "$line" ] || { echo "bench-demos: $scene: no timing line from icedem-gui" >&2; exit 1; }
    rates+=("$(sed -E 's/.*\(([0-9.e+-]+)x real time.*/\1/' <<< "$line")")
    ms+=("$(sed -E 's/.*\(([0-9.]+) ms a frame\).*/\1/' <<< "$line")")
    case "$line" in *"up to run.duration"*) ended=" (ran to its end)" ;; esac
  done
  median=$(printf '%s\n' "${rates[@]}" | sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}')
  slowest=$(printf '%s\n' "${rates[@]}" | sort -g | head -1)
  msmed=$(printf '%s\n' "${ms[@]}" | sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}')
  printf '%-32s %10s %10s %10s %s%s\n' "$(basename "$scene")" "$median" "$slowest" "$msmed" "${rates[*]}" "$ended"
done
rm -f /tmp/bench-demos.png
