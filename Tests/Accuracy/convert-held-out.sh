#!/usr/bin/env bash
# Converts the calibration's held-out scenes, models of Debian's assimp-testmodels that the fit
# never sees, from their Collada and 3DS files to binary glTF with assimp's command-line tool
# (assimp-utils), into the folder given: duck.glb, teapots.glb, cubes_with_alpha.glb. Prints
# their paths, one a line.
set -euo pipefail
out="${1:?usage: convert-held-out.sh OUTDIR}"
models=/usr/share/assimp/models
mkdir -p "${out}"
for source in Collada/duck.dae Collada/teapots.DAE 3DS/cubes_with_alpha.3DS; do
    name="$(basename "${source%.*}")"
    if ! assimp export "${models}/${source}" "${out}/${name}.glb" -fglb2 >"${out}/${name}.log" 2>&1; then
        echo "convert-held-out.sh: assimp could not convert ${models}/${source}:" >&2
        cat "${out}/${name}.log" >&2
        exit 1
    fi
    echo "${out}/${name}.glb"
done
