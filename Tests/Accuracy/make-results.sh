#!/usr/bin/env bash
# Regenerates Tests/Accuracy/RESULTS.md: runs the time-against-error and skip benchmarks and the
# calibration of the quality presets on this machine's Vulkan device (lavapipe on CI machines)
# into Results/<device>/ and
# Tests/Benchmarks/Results/, then draws the plots and writes the tables. Results of other devices
# (the H100 runs through the device tool) are the JSON files already committed there; to add one,
# run the two benchmarks on that machine with the same arguments and copy their output in.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake --build --preset release --target hbao_accuracy_benchmark hbao_skip_benchmark \
    hbao_accuracy_tests hbao_stress_tests hbao_calibrate
# The stress program prints its table of every case at the end.
./build/release/Tests/Stress/hbao_stress_tests --gtest_brief=1 | sed -n '/^=== Numerical stress/,$p' \
    | grep -v '^\[' > Tests/Accuracy/Results/lavapipe/stress_tests.txt
./build/release/Tests/Accuracy/hbao_accuracy_tests > Tests/Accuracy/Results/lavapipe/accuracy_tests.txt
./build/release/Tests/Accuracy/hbao_accuracy_benchmark --width 320 --height 180 --frames 5 \
    --out Tests/Accuracy/Results/lavapipe | grep -v '\[#'
./build/release/Tests/hbao_skip_benchmark --size 640x360 --frames 20 --warmup 3 --cpu-calls 500 \
    --json Tests/Benchmarks/Results/skip_benchmark_lavapipe_640x360.json \
    > Tests/Benchmarks/Results/skip_benchmark_lavapipe_640x360.txt
# The calibration: its held-out models converted from Collada and 3DS now.
mapfile -t held < <(bash Tests/Accuracy/convert-held-out.sh build/release/Tests/Accuracy/held-out)
./build/release/Tests/Accuracy/hbao_calibrate --width 320 --height 180 --frames 5 \
    $(printf -- '--held-out %s ' "${held[@]}") --out Tests/Accuracy/Results/lavapipe | grep -v '\[#'
/usr/bin/python3 Tests/Accuracy/make_results.py
