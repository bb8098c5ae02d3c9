#!/usr/bin/env bash
# Launch of several fieldlens builds (or settings) to the whole log on screen, alternating
# on one Xvfb so each gets the same machine load (94444cc:BENCHMARKS.md "App: launch").
#   scripts/compare_launch.sh ROUNDS LOG NAME=COMMAND...
# e.g. scripts/compare_launch.sh 4 ../shared/fixtures/game1_v6.rcg.gz before=../old/build/app/fieldlens \
#        now=build/app/fieldlens "glfw-context=env FIELDLENS_GLFW_CONTEXT=1 build/app/fieldlens"
# Prints per run: the main thread's CPU at the first frame swapped, the wall time and the
# process CPU at the whole log on screen (FIELDLENS_TRACE_STARTUP), and the load average.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 3 ] || { echo "usage: $0 ROUNDS LOG NAME=COMMAND..." >&2; exit 2; }
rounds=$1
log=$2
shift 2

# shellcheck source=own_xvfb.sh
source scripts/own_xvfb.sh
start_own_xvfb compare_launch

for _ in $(seq "$rounds"); do
  for entry in "$@"; do
    name=${entry%%=*}
    command=${entry#*=}
    # shellcheck disable=SC2086  # the command is split on purpose (env VAR=... BIN)
    out=$(FIELDLENS_TRACE_STARTUP=1 FIELDLENS_EXIT_WHEN_LOADED=1 $command "$log" 2>&1 || true)
    first=$(echo "$out" | sed -nE 's/^startup: first frame swapped at [0-9]+ ms \(main thread CPU ([0-9]+).*/\1/p')
    whole=$(echo "$out" | sed -nE 's/^startup: whole log .* at ([0-9]+) ms after exec \(process CPU ([0-9]+).*/\1 ms, process CPU \2 ms/p')
    echo "$name: main thread CPU at the first frame ${first:-?} ms; whole log on screen ${whole:-?}; load $(cut -d' ' -f1 /proc/loadavg)"
  done
done
