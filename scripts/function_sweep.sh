#!/usr/bin/env bash
# Accuracy and speed of `cardio4d function` on the phantom (docs/FUNCTION.md): for each
# phantom spec and chamber, runs the function command on `phantom:SPEC` (automatic seed) and
# compares with the truth.json of the same phantom (the truth is closed-form and does not
# depend on the grid, so it is written from a 16^3 one); prints one table row: per-phase volume
# error (largest |%|), EF error (percentage points) and segmentation seconds per phase.
# usage: scripts/function_sweep.sh BUILD_DIR "SPEC1" "SPEC2" ...   (SPEC: phantom keys, e.g.
#        "size=192 ef=45 noise=0"; each key becomes a `cardio4d phantom --key value` option)
set -euo pipefail
bin="$1/src/app/cardio4d"
shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '| phantom | chamber | max volume error | EF truth | EF measured | EF error (pp) | EF fit | s/phase |\n'
printf '|---|---|---|---|---|---|---|---|\n'
for spec in "$@"; do
  opts=()
  for kv in $spec; do
    case "${kv%%=*}" in size | dims | spacing) ;; *) opts+=("--${kv%%=*}" "${kv#*=}") ;; esac
  done
  "$bin" phantom --out "$work/p" --size 16 "${opts[@]}" > /dev/null
  for chamber in lv rv; do
    "$bin" function "phantom:${spec// /,}" --chamber "$chamber" --json > "$work/f.json"
    python3 - "$work/p/truth.json" "$work/f.json" "$spec" "$chamber" <<'PY'
import json, sys
truth, f = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
t = truth["chamber_volume_ml"][sys.argv[4].upper()]
err = max(abs(m / e - 1) for m, e in zip(f["volumes_ml"], t)) * 100
ef_t = (max(t) - min(t)) / max(t)
print(f"| {sys.argv[3]} | {sys.argv[4].upper()} | {err:.2f} % | {100*ef_t:.1f} % | "
      f"{100*f['ef']:.1f} % | {100*(f['ef']-ef_t):+.2f} | {100*f['ef_fit']:.1f} % | "
      f"{f['seconds_per_phase']:.2f} |")
PY
  done
  rm -rf "$work/p"
done
