#!/usr/bin/env bash
# cardio4d set-up on Debian 12: installs the Debian packages that are missing (quiet when none
# are), builds Release incrementally into build/, then
#   scripts/setup.sh run    runs the workstation on the built-in phantom (a headless render
#                           under Xvfb where there is no display)
#   scripts/setup.sh test   extracts the real sample data and runs the whole test suite
#   scripts/setup.sh build  only installs and builds
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:-run}
build=${CARDIO4D_BUILD_DIR:-$root/build}

packages=(build-essential cmake pkg-config libvtk9-dev libglfw3-dev libimgui-dev libopenexr-dev
  libusb-1.0-0-dev libserialport-dev libgdcm-dev libvtk-dicom-dev googletest libgtest-dev
  libbenchmark-dev nlohmann-json3-dev libavcodec-dev libavformat-dev libswscale-dev xvfb xauth
  unzip jq python3-pydicom)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd=sudo
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

[ -f "$build/CMakeCache.txt" ] || cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" -- --no-print-directory | grep -vE '^\[|Built target|Consolidate|^Scanning' || true
[ -x "$build/src/app/cardio4d" ] || { echo "setup: build failed" >&2; exit 1; }

# Debian's VTK is GLX-only: without a display, everything that renders runs under Xvfb.
with_display() {
  if [ -n "${DISPLAY:-}" ] && command -v xdpyinfo >/dev/null && xdpyinfo >/dev/null 2>&1; then
    "$@"
  else
    xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
  fi
}

case "$mode" in
  build) ;;
  run)
    if [ -n "${DISPLAY:-}" ]; then
      "$build/src/app/cardio4d" view
    else
      with_display "$build/src/app/cardio4d" view --headless --out "$root/build/headless"
    fi
    ;;
  test)
    "$root/scripts/fetch-sample-data.sh"
    with_display ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 600
    ;;
  *) echo "usage: scripts/setup.sh [run|test|build]" >&2; exit 2 ;;
esac
