#!/usr/bin/env bash
# Installs every Debian 12 package IceDEM needs (see ../shared/notes/stack.md). Idempotent.
set -euo pipefail
PACKAGES=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev libassimp-dev libtomlplusplus-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
  libimgui-dev libglfw3-dev libosmesa6-dev libstb-dev
  xvfb xauth clang-format
  time  # /usr/bin/time: peak memory in scripts/bench-memory.sh and the README
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  echo "installing: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
