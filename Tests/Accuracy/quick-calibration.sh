#!/usr/bin/env bash
# The calibration's quick run, as CTest runs it: the held-out models converted from Collada and
# 3DS now, then hbao_calibrate --quick at a small size on one of them. Fails if either step does,
# or if the fit came out worse than the original values (hbao_calibrate exits 2 then).
set -euo pipefail
calibrate="${1:?usage: quick-calibration.sh HBAO_CALIBRATE OUTDIR}"
out="${2:?usage: quick-calibration.sh HBAO_CALIBRATE OUTDIR}"
here="$(dirname "$0")"
mapfile -t models < <(bash "${here}/convert-held-out.sh" "${out}/held-out")
"${calibrate}" --quick --width 96 --height 54 --rays 64 --frames 1 --held-out "${models[2]}" \
    --out "${out}" --cache "${out}/cache"
grep -q '"set": "held-out"' "${out}/calibration.json"
