#!/usr/bin/env bash
# The window's CPU playing the sample at 1x, per thread, in exact nanoseconds: the first field
# of /proc/PID/task/*/schedstat (time on a core), summed over SECONDS after 3 s of settling,
# under an Xvfb of our own; several builds alternated round by round so each sees the same load.
#   scripts/window_cpu.sh SECONDS ROUNDS NAME=COMMAND [NAME=COMMAND ...]
#   e.g. scripts/window_cpu.sh 10 3 before=/tmp/old/build/app/fieldlens now=build/app/fieldlens \
#          "1thread=env LP_NUM_THREADS=0 build/app/fieldlens"
# Prints per run: the process's CPU % of one core, per thread (by name) and Xvfb's meanwhile.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:?seconds}
rounds=${2:?rounds}
shift 2
[ $# -gt 0 ] || { echo "window_cpu: give NAME=COMMAND ..." >&2; exit 2; }

# shellcheck source=own_xvfb.sh
source scripts/own_xvfb.sh
start_own_xvfb window_cpu

snapshot() {  # snapshot PID: "tid name run_ns" per thread
  local pid=$1 t
  for t in /proc/"$pid"/task/*; do
    [ -r "$t/schedstat" ] || continue
    printf '%s %s %s\n' "${t##*/}" "$(tr ' ' '_' <"$t/comm")" "$(cut -d' ' -f1 "$t/schedstat")"
  done
}

echo "== Xvfb on $DISPLAY; ${seconds} s after 3 s, $rounds rounds; load average: $(cut -d' ' -f1-3 /proc/loadavg)"
for round in $(seq "$rounds"); do
  for spec in "$@"; do
    name=${spec%%=*}
    command=${spec#*=}
    # shellcheck disable=SC2086  # the command is words on purpose
    env FIELDLENS_AUTOPLAY=1 $command >"$work/out.log" 2>&1 &
    pid=$!
    sleep 3
    snapshot "$pid" >"$work/a"
    xa=$(cut -d' ' -f1 /proc/"$xvfb_pid"/schedstat)
    sleep "$seconds"
    snapshot "$pid" >"$work/b"
    xb=$(cut -d' ' -f1 /proc/"$xvfb_pid"/schedstat)
    kill "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    awk -v name="$name" -v round="$round" -v s="$seconds" -v x=$((xb - xa)) '
      NR == FNR { a[$1] = $3; next }
      { d = $3 - a[$1]; by[$2] += d; total += d }
      END {
        line = sprintf("%s (round %d): %.2f %%", name, round, total / s / 1e7)
        for (n in by) if (by[n] > 0) line = line sprintf(", %s %.2f", n, by[n] / s / 1e7)
        printf "%s; Xvfb %.2f %%\n", line, x / s / 1e7
      }' "$work/a" "$work/b"
  done
done
echo "== load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
