#!/usr/bin/env bash
# Builds the fuzz preset (clang's libFuzzer, ASan + UBSan) and fuzzes every target of Tests/Fuzz
# for a fixed time each, one after another (each is one process: two cores hold a target and the
# rest of the machine). Each starts from a copy of its seed corpus in a temporary folder, so that
# the inputs libFuzzer adds never reach the repository.
#
# Exits non-zero when any target finds anything: a crash, a leak, a UBSan report, an input that
# runs past 10 s or takes more than 2 GiB, or a broken invariant (FuzzCheck.h). It then prints the
# target, the end of libFuzzer's report and the input that caused it, and keeps the temporary
# folder; after a clean run it removes it.
#
#   bash Tests/Fuzz/run-fuzzers.sh [SECONDS_PER_TARGET]   (default 40, or $HBAO_FUZZ_SECONDS)
#
# To replay a reproducer: build/fuzz/Tests/Fuzz/<binary> <file>.
set -uo pipefail
cd "$(dirname "$0")/../.."

seconds=${1:-${HBAO_FUZZ_SECONDS:-40}}
if ! [[ "${seconds}" =~ ^[1-9][0-9]*$ ]]; then
    echo "run-fuzzers: SECONDS_PER_TARGET must be a positive integer, not '${seconds}'" >&2
    exit 2
fi
jobs=$(nproc 2>/dev/null || echo 2)

# Corpus/<name>/ seeds build/fuzz/Tests/Fuzz/<binary>.
targets=(
    GltfLoader:hbao_fuzz_gltf_loader
    Console:hbao_fuzz_console
    PluginDescriptor:hbao_fuzz_plugin_descriptor
    Projection:hbao_fuzz_projection
    Parameters:hbao_fuzz_parameters
)

echo "=== fuzz: configure and build"
if ! cmake --preset fuzz >/dev/null || ! cmake --build --preset fuzz -j "${jobs}"; then
    echo "=== fuzz: BUILD FAILED"
    exit 1
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/hbao-fuzz.XXXXXX")
export UBSAN_OPTIONS="print_stacktrace=1${UBSAN_OPTIONS:+:${UBSAN_OPTIONS}}"
failed=()
for entry in "${targets[@]}"; do
    name=${entry%%:*}
    binary=build/fuzz/Tests/Fuzz/${entry#*:}
    corpus=${work}/${name}/corpus
    findings=${work}/${name}/findings
    log=${work}/${name}/log.txt
    mkdir -p "${corpus}" "${findings}"
    cp Tests/Fuzz/Corpus/"${name}"/* "${corpus}"/
    seeds=$(find "${corpus}" -type f | wc -l)
    echo "=== fuzz: ${name} for ${seconds} s from ${seeds} seeds"
    "${binary}" -max_total_time="${seconds}" -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix="${findings}/" -print_final_stats=1 "${corpus}" >"${log}" 2>&1
    rc=$?
    reproducers=$(find "${findings}" -type f | sort)
    if [ ${rc} -ne 0 ] || [ -n "${reproducers}" ]; then
        echo "=== fuzz: ${name} FAILED (libFuzzer exit ${rc}); the end of its log, ${log}:"
        tail -n 60 "${log}"
        if [ -n "${reproducers}" ]; then
            while IFS= read -r r; do
                echo "=== fuzz: ${name}: reproducer ${r}"
                echo "    replay: ${binary} ${r}"
            done <<<"${reproducers}"
        else
            echo "=== fuzz: ${name}: libFuzzer wrote no reproducer"
        fi
        failed+=("${name}")
        continue
    fi
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "${log}")
    added=$(($(find "${corpus}" -type f | wc -l) - seeds))
    echo "=== fuzz: ${name} passed: ${runs:-?} inputs, ${added} new in the corpus"
done

if [ ${#failed[@]} -ne 0 ]; then
    echo "=== fuzz: FAILED: ${failed[*]} (logs, corpora and reproducers kept in ${work})"
    exit 1
fi
rm -rf "${work}"
echo "=== fuzz: all ${#targets[@]} targets passed, ${seconds} s each"
