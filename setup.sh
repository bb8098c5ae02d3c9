#!/usr/bin/env bash
# Set up fieldlens on a Debian 12 machine and run it:
#   ./setup.sh run    install what is missing, build, open the GUI (or a headless frame)
#   ./setup.sh test   install what is missing, build, run every test
# Idempotent: packages already present are not touched, the build is incremental.
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  build-essential cmake ninja-build pkg-config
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
# Ninja schedules the objects of every target at once (make waits target by target), and the
# unity build compiles the sources 8 to a file (a clean build in about half the time); a build
# folder made earlier keeps the generator and the setting it was made with.
generator() { [ -f "$1/CMakeCache.txt" ] || echo "-GNinja -DFIELDLENS_UNITY_BUILD=ON"; }
cmake -S . -B build $(generator build) -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"

# The sanitizer builds of `test` (README, "Tests"): their own folders, only the suites that
# cover untrusted input and threads, so the whole test command stays well under 15 minutes.
# The default ASan list is what reads untrusted bytes (logs, datagrams, agents' files, text);
# FIELDLENS_ASAN_ALL=1 adds the real-game model suites, the writer and the spill tests.
asan_targets=(test_rcg_reader test_decoder_captures test_sexpr test_timeline test_decoder_fast
  test_rcg_parallel test_piece_crew test_gzip_whole test_binary_monitor test_packed_show_decoder
  test_show_number_scan test_show_line_tokens test_monitor_live fuzz_sexpr_show fuzz_binary_monitor
  text_tests test_agentlog fuzz_agent_log fuzz_debug_message)
[ "${FIELDLENS_ASAN_ALL:-0}" = 1 ] && asan_targets+=(model_real_game_tests model_shots_tests test_rcg_writer test_timeline_bound)
tsan_targets=(test_rcg_parallel test_piece_crew test_timeline test_timeline_bound)
sanitized_tests() {  # folder, -fsanitize list, tests not to run (regex), targets...
  local dir=$1 sanitize=$2 skip=$3 start=$SECONDS
  shift 3
  cmake -S . -B "$dir" $(generator "$dir") -DCMAKE_BUILD_TYPE=Release -DFIELDLENS_NATIVE=OFF -DFIELDLENS_SANITIZE="$sanitize" >/dev/null
  cmake --build "$dir" -j"$jobs" --target "$@"
  # Only the executables built here: the others register as *_NOT_BUILT.
  ctest --test-dir "$dir" --output-on-failure -j"$jobs" -E "_NOT_BUILT\$|$skip"
  echo "setup: -fsanitize=$sanitize build and tests took $((SECONDS - start)) s"
}

case "${1:-run}" in
  run)  shift || true; exec ./build/app/fieldlens "$@" ;;
  test)
    ctest --test-dir build --output-on-failure -j"$jobs"
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
      sanitized_tests build-asan address,undefined '^fuzz_info$' "${asan_targets[@]}"
    # TSan (FIELDLENS_TSAN=0 leaves it out): only the tests where threads meet; the spill and
    # fault-matrix tests are single-threaded and took most of its time.
    if [ "${FIELDLENS_TSAN:-1}" = 1 ]; then
      TSAN_OPTIONS=halt_on_error=1 sanitized_tests build-tsan thread \
        '^fuzz_|TimelineBound\.(Spilled|ABoundSet|MemoryStays|AnUnwritable|DamagedSpilled|ADiskThat|MessagesPast)|RcgParallel\.(Cut|Corrupted)' \
        "${tsan_targets[@]}"
    fi
    ;;
  *)    echo "usage: $0 run|test" >&2; exit 2 ;;
esac
