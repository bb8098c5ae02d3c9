#!/usr/bin/env bash
# The window's launch time and CPU use under Xvfb (BENCHMARKS.md "App: frames").
#   scripts/measure_gui.sh [BUILD_DIR] [LOG]
# 1. launch: FIELDLENS_TRACE_STARTUP prints when the first frame with shows and the whole
#    log are on screen, measured from the process's own start time (/proc/self/stat).
# 2. CPU %: utime+stime of the fieldlens process (/proc/PID/stat fields 14+15) over 5 s,
#    paused (idle window) and playing the sample at 1x (FIELDLENS_AUTOPLAY=1).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
log=${2:-../shared/fixtures/game1_v6.rcg.gz}
bin="$build/app/fieldlens"
export XDG_CONFIG_HOME=$(mktemp -d)

echo "== launch to loaded $log"
for i in 1 2 3; do
  FIELDLENS_TRACE_STARTUP=1 FIELDLENS_EXIT_AFTER_FRAMES=400 xvfb-run -a -s "-screen 0 1280x800x24" \
    "$bin" "$log" 2>&1 | grep '^startup' || true
done

cpu_of() {  # cpu_of NAME ENV...: CPU % of fieldlens over 5 s, after 3 s of settling
  local name=$1; shift
  env "$@" xvfb-run -a -s "-screen 0 1280x800x24" "$bin" >/dev/null 2>&1 &
  local runner=$!
  local pid=""
  for _ in $(seq 50); do pid=$(pgrep -P "$runner" -f "$bin" || true); [ -n "$pid" ] && break
    pid=$(pgrep -n -f "^$bin\$" || true); [ -n "$pid" ] && break; sleep 0.1; done
  sleep 3
  local hz; hz=$(getconf CLK_TCK)
  local a; a=$(awk '{print $14+$15}' "/proc/$pid/stat")
  sleep 5
  local b; b=$(awk '{print $14+$15}' "/proc/$pid/stat")
  echo "$name: $(awk -v a="$a" -v b="$b" -v hz="$hz" 'BEGIN{printf "%.1f", (b-a)/hz/5*100}') % CPU (pid $pid)"
  kill "$pid" 2>/dev/null || true
  wait "$runner" 2>/dev/null || true
}
echo "== CPU"
cpu_of "paused (sample, idle window)" FIELDLENS_NOTHING=1
cpu_of "playing the sample at 1x" FIELDLENS_AUTOPLAY=1
rm -rf "$XDG_CONFIG_HOME"
