#!/usr/bin/env bash
# The window's launch time and CPU use under Xvfb (94444cc:BENCHMARKS.md "App: frames").
#   scripts/measure_gui.sh [BUILD_DIR] [LOG] [RUNS]
# 1. launch: FIELDLENS_TRACE_STARTUP prints when the window, the first frame with shows and
#    the whole log are on screen, measured from the process's own start time (/proc/self/stat).
# 2. CPU %: time on a core of all of fieldlens's threads (the first field of
#    /proc/PID/task/*/schedstat, nanoseconds) over 5 s after 3 s of settling, paused (idle window) and playing the sample at 1x
#    (FIELDLENS_AUTOPLAY=1).
# One Xvfb of our own on a free display (-displayfd), and fieldlens started directly with
# DISPLAY set, so `$!` is fieldlens's own pid (no xvfb-run in between to search under).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
log=${2:-../shared/fixtures/game1_v6.rcg.gz}
runs=${3:-5}
bin="$build/app/fieldlens"
[ -x "$bin" ] || { echo "measure_gui: no $bin (build it first)" >&2; exit 2; }

# shellcheck source=own_xvfb.sh
source scripts/own_xvfb.sh
start_own_xvfb measure_gui
echo "== Xvfb on $DISPLAY; load average: $(cut -d' ' -f1-3 /proc/loadavg)"

echo "== launch to loaded $log ($runs runs)"
for _ in $(seq "$runs"); do
  FIELDLENS_TRACE_STARTUP=1 FIELDLENS_EXIT_WHEN_LOADED=1 \
    "$bin" "$log" 2>&1 | sed -nE \
      -e 's/^startup: context made current at ([0-9]+) ms \(main thread CPU ([0-9]+).*/window + GL context \1 ms (main thread CPU \2 ms), /p' \
      -e 's/^startup: first frame swapped at ([0-9]+) ms \(main thread CPU ([0-9]+).*/first frame \1 ms (main thread CPU \2 ms), /p' \
      -e 's/^startup: whole log \(([0-9]+) shows\) loaded and on screen at ([0-9]+) ms after exec \(process CPU ([0-9]+).*/whole log (\1 shows) on screen \2 ms (process CPU \3 ms)/p' |
      tr -d '\n' || true
  echo
done

run_ns() {  # run_ns PID: nanoseconds on a core of all its threads (first field of schedstat)
  cat /proc/"$1"/task/*/schedstat 2>/dev/null | awk '{s += $1} END {printf "%d", s}'
}
cpu_of() {  # cpu_of NAME ENV...: CPU % of fieldlens over 5 s, after 3 s of settling
  local name=$1; shift
  env "$@" "$bin" >"$work/cpu.log" 2>&1 &
  local pid=$!
  sleep 3
  local a b xa xb
  a=$(run_ns "$pid")
  xa=$(run_ns "$xvfb_pid")
  sleep 5
  b=$(run_ns "$pid")
  xb=$(run_ns "$xvfb_pid")
  echo "$name: $(awk -v a="$a" -v b="$b" 'BEGIN{printf "%.2f", (b-a)/5e7}') % CPU (all threads, schedstat, 5 s, pid $pid; Xvfb meanwhile $(awk -v a="$xa" -v b="$xb" 'BEGIN{printf "%.2f", (b-a)/5e7}') %)"
  kill "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
}
echo "== CPU (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
cpu_of "paused (sample, idle window)" FIELDLENS_NOTHING=1
cpu_of "playing the sample at 1x" FIELDLENS_AUTOPLAY=1
