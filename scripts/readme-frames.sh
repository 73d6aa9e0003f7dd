#!/usr/bin/env bash
# The frame sequence of the quick scene's fracture process shown in the README, made by one
# command: PNG frames through OSMesa (no display), then copies of t = 0.5, 1.25, 2 and 2.75 s
# to doc/quick-sequence/ and of t = 2 s to doc/quick-bow.png.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/quick-frames}
${ICEDEM:-build/app/icedem} render assets/scenes/quick.toml --out "$out" --fps 4 --until 3 --view bow --size 1280x720
mkdir -p doc/quick-sequence
cp "$out/frame_00008.png" doc/quick-bow.png
for f in 2 5 8 11; do cp "$out/frame_$(printf %05d $f).png" "doc/quick-sequence/frame_$(printf %05d $f).png"; done
echo "frames in $out; doc/quick-bow.png is t = 2 s; doc/quick-sequence/ holds t = 0.5, 1.25, 2, 2.75 s"
