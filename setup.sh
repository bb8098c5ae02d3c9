#!/usr/bin/env bash
# Set up fieldlens on a Debian 12 machine and run it:
#   ./setup.sh run    install what is missing, build, open the GUI (or a headless frame)
#   ./setup.sh test   install what is missing, build, run every test
# Idempotent: packages already present are not touched, the build is incremental.
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  build-essential cmake pkg-config
  libimgui-dev libglfw3-dev libeigen3-dev libstb-dev
  libgl-dev libegl-dev libgles-dev libopengl-dev
  libegl-mesa0 libgl1-mesa-dri libglx-mesa0 libgl1
  libgtest-dev libgmock-dev libbenchmark-dev
  zlib1g-dev libdeflate-dev libcli11-dev nlohmann-json3-dev
  xvfb xauth
  libxtst-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"

case "${1:-run}" in
  run)  shift || true; exec ./build/app/fieldlens "$@" ;;
  test) ctest --test-dir build --output-on-failure -j"$jobs" ;;
  *)    echo "usage: $0 run|test" >&2; exit 2 ;;
esac
