#!/usr/bin/env bash
# Regenerates assets/sample/game1_goal_excerpt.rcg.gz: the ULG6 header, the server_param,
# player_param and player_type lines of the real game1 log, then the play mode and team
# lines in force at the excerpt's start, then every line of cycles FIRST..LAST as the
# server wrote them. The default range holds the goal_r at cycle 1138 and the kick-off after.
#   scripts/make_sample.sh [FIXTURE] [FIRST] [LAST]
set -euo pipefail
cd "$(dirname "$0")/.."
src=${1:-../shared/fixtures/game1_v6.rcg.gz}
first=${2:-1000}
last=${3:-1200}
out=assets/sample/game1_goal_excerpt.rcg.gz
zcat "$src" | awk -v first="$first" -v last="$last" '
  NR == 1 { print; next }
  /^\((server_param|player_param|player_type) / { print; next }
  {
    if (match($0, /^\((show|playmode|team|msg) [0-9]+/) == 0) next
    split(substr($0, 2, RLENGTH - 1), f, " "); cycle = f[2] + 0
    if (cycle < first) {
      if (f[1] == "playmode") pm = $0
      if (f[1] == "team") team = $0
      next
    }
    if (cycle > last) exit
    if (!started) { if (pm != "") print pm; if (team != "") print team; started = 1 }
    print
  }' | gzip -9n > "$out"
ls -l "$out"
