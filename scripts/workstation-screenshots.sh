#!/usr/bin/env bash
# The workstation screenshots in docs/images/, each taken by replaying a script of
# docs/workstation/ (view --script ... --screenshot-at-end). Needs a display: run under xvfb-run,
#   xvfb-run -a -s "-screen 0 1280x1024x24" scripts/workstation-screenshots.sh [BUILD] [SAMPLES]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$here/build}/src/app/cardio4d
samples=${2:-$here/.cache/samples}
# Each shot starts from the default workspace: its own empty XDG state folder, so that neither
# the user's saved workspace of the study nor the previous shot's is restored.
state=$(mktemp -d)
trap 'rm -rf "$state"' EXIT
shot() {  # INPUT SIZE LAYOUT SCRIPT PNG
  rm -rf "${state:?}"/*
  XDG_STATE_HOME=$state "$bin" view "$1" --size "$2" --layout "$3" \
    --script "$here/docs/workstation/$4" --screenshot-at-end "$here/docs/images/$5"
}
shot phantom: 900x675 2x2 phantom-2x2.txt workstation-2x2-phantom.png
shot phantom: 800x600 1x3 phantom-1x3.txt workstation-1x3-phantom.png
shot "$samples/cranium/cranium.mhd" 900x675 2x2 head-2x2.txt workstation-2x2-head.png
