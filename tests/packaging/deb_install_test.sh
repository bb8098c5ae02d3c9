#!/usr/bin/env bash
# The .deb as a user gets it: `cpack -G DEB` in the build folder, the package unpacked into a
# temporary root (dpkg -x), and the installed fieldlens run from there (--version, and info on
# a real log). Exit 77 (skipped) when the fixture log is absent.
set -euo pipefail
build=$1 version=$2 log=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if ! (cd "$build" && cpack -G DEB -B "$work/pkg" >"$work/cpack.log" 2>&1); then
  cat "$work/cpack.log"
  exit 1
fi
deb=$(ls "$work"/pkg/fieldlens_*.deb)
echo "package: $(basename "$deb")"
dpkg-deb --field "$deb" Package Version Architecture Depends
depends=$(dpkg-deb --field "$deb" Depends)
for need in libglfw3 libc6 libstdc++6 libgl1-mesa-dri; do
  [[ $depends == *"$need"* ]] || { echo "Depends lacks $need: $depends"; exit 1; }
done

dpkg -x "$deb" "$work/root"
bin=$work/root/usr/bin/fieldlens
for f in usr/bin/fieldlens usr/share/applications/fieldlens.desktop \
         usr/share/icons/hicolor/scalable/apps/fieldlens.svg usr/share/man/man1/fieldlens.1 \
         usr/share/fieldlens/formations/4-4-2.json; do
  [ -e "$work/root/$f" ] || { echo "missing from the package: /$f"; exit 1; }
done

got=$("$bin" --version)
[ "$got" = "fieldlens $version" ] || { echo "--version printed '$got', expected 'fieldlens $version'"; exit 1; }
echo "$got"

if [ ! -f "$log" ]; then
  echo "skipped the info check: $log is absent (../shared/fixtures)"
  exit 77
fi
json=$("$bin" info "$log" --json)
echo "$json" | grep -q "\"shows\": 199" || { echo "info from the installed binary: $json"; exit 1; }
echo "info from the installed binary: ok"
