#!/usr/bin/env bash
# d3d11-vs-vulkan.sh OUT_DIR [RUNS]
#
# The D3D11 benchmark under wine, on wined3d (over llvmpipe) and on DXVK (over lavapipe), against
# the Vulkan benchmark on lavapipe, at 640x360, in one run on one machine: Vulkan, wined3d, DXVK,
# RUNS times in turn (default 2), 30 frames after 3 of warm-up each. Needs the release and windows
# presets built (the windows configure fetches DXVK). Writes each program's output to
# OUT_DIR/<driver>_run<N>.txt (and the Vulkan benchmark's JSON beside its text).
set -euo pipefail
cd "$(dirname "$0")/../.."
[ $# -ge 1 ] || { echo "usage: d3d11-vs-vulkan.sh OUT_DIR [RUNS]" >&2; exit 2; }
out=$1 runs=${2:-2}
mkdir -p "$out"
vulkan=build/release/Tests/hbao_vulkan_benchmark
d3d11=build/windows/Tests/Windows/hbao_d3d11_benchmark.exe
dxvk=build/windows/Tests/Windows/wine-dxvk/hbao_d3d11_benchmark.exe
for program in "$vulkan" "$d3d11" "$dxvk"; do
    [ -f "$program" ] || { echo "d3d11-vs-vulkan: $program is not built" >&2; exit 1; }
done
export WINEPREFIX=$PWD/build/windows/Tests/Windows/wine-prefix
args=(--size 640x360 --frames 30 --warmup 3)
for run in $(seq "$runs"); do
    echo "run $run: Vulkan"
    "$vulkan" "${args[@]}" --json "$out/vulkan_run$run.json" >"$out/vulkan_run$run.txt"
    echo "run $run: D3D11 on wined3d"
    bash Tests/Windows/run-under-wine.sh --display --stdout "$out/wined3d_run$run.txt" "$d3d11" \
        "${args[@]}" 2>/dev/null
    echo "run $run: D3D11 on DXVK"
    bash Tests/Windows/run-under-wine.sh --display --native d3d11 --native dxgi \
        --stdout "$out/dxvk_run$run.txt" "$dxvk" "${args[@]}" 2>/dev/null
done
