# Sourced by the GUI measuring scripts: an Xvfb of their own on a free display (-displayfd),
# killed on exit with the script's scratch folder. Sets $work, $xvfb_pid and DISPLAY.
#   start_own_xvfb SCRIPT_NAME
start_own_xvfb() {
  work=$(mktemp -d)
  export XDG_CONFIG_HOME="$work/config"
  # A fresh config gives fieldlens's first-run defaults (the analysis on); WINDOW_SETTINGS=FILE
  # measures with that settings file instead (e.g. the overlays off).
  if [ -n "${WINDOW_SETTINGS:-}" ]; then
    mkdir -p "$XDG_CONFIG_HOME/fieldlens"
    cp "$WINDOW_SETTINGS" "$XDG_CONFIG_HOME/fieldlens/settings.json"
  fi
  xvfb_pid=""
  trap 'stop_own_xvfb' EXIT
  # -noreset, as a desktop's X server with its other clients: otherwise this Xvfb resets
  # whenever its last client quits (xkbcomp again, 50-70 ms of CPU), just as the next run
  # starts and waits to connect (94444cc:BENCHMARKS.md "App: launch"). OWN_XVFB_RESET=1: as before.
  local reset=-noreset
  [ "${OWN_XVFB_RESET:-0}" = 1 ] && reset=""
  Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp $reset 3>"$work/display" >"$work/xvfb.log" 2>&1 &
  xvfb_pid=$!
  for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.05; done
  [ -s "$work/display" ] || { echo "$1: Xvfb did not start:" >&2; cat "$work/xvfb.log" >&2; exit 1; }
  export DISPLAY=":$(head -n1 "$work/display")"
}

stop_own_xvfb() {
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null && wait "$xvfb_pid" 2>/dev/null
  rm -rf "$work"
}
