#!/usr/bin/env bash
# Builds and runs every test: the release configuration, then the same tests under
# AddressSanitizer + UndefinedBehaviorSanitizer, then the plugin's tests under ThreadSanitizer,
# then the Windows build (mingw-w64) and its tests under wine (Tests/Windows); then fuzzes each
# libFuzzer target for a fixed time (Tests/Fuzz/run-fuzzers.sh; HBAO_FUZZ_SECONDS each, 40 by
# default). Exits non-zero if any build or test fails or any fuzzer finds anything.
set -uo pipefail
cd "$(dirname "$0")/.."

jobs=$(nproc 2>/dev/null || echo 2)
status=0
for preset in release asan tsan windows; do
    echo "=== ${preset}: configure and build"
    if ! cmake --preset "${preset}" >/dev/null || ! cmake --build --preset "${preset}" -j "${jobs}"; then
        echo "=== ${preset}: BUILD FAILED"
        status=1
        continue
    fi
    echo "=== ${preset}: tests"
    ctest --preset "${preset}" -j "${jobs}" || status=1
done
bash Tests/Fuzz/run-fuzzers.sh || status=1
exit ${status}
