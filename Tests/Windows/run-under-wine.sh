#!/usr/bin/env bash
# run-under-wine.sh [--display] [--native DLL]... [--stdout FILE] EXE [ARGS...]
#
# Runs a Windows executable of the windows build under Debian's wine, in the prefix WINEPREFIX
# (made on first use: about 5 s and 700 MB). Its exit status is the program's, or 77 (CTest's
# skip) when wine, or with --display Xvfb, is not installed.
#   --display     starts an Xvfb of its own on a free display for the run and stops it, by its
#                 process id, afterwards: wine's D3D needs an X display (without one,
#                 D3D12CreateDevice fails with DXGI_ERROR_UNSUPPORTED, 0x887a0004)
#   --native DLL  loads DLL from beside the executable instead of wine's own (WINEDLLOVERRIDES)
#   --stdout FILE writes the program's standard output to FILE, line ends as on Linux
# The program's output goes to a file first and is shown afterwards: wine's helper processes and
# its wineserver inherit the program's output, and a pipe held open by them would hold CTest until
# they exit. The wineserver of WINEPREFIX is stopped at the end, so that no two runs share it:
# the tests that run this script take the CTest resource lock hbao_wine_prefix.
set -euo pipefail

display=0 native="" stdout=""
while [ $# -gt 0 ]; do
    case $1 in
        --display) display=1; shift;;
        --native) native+="${native:+,}$2"; shift 2;;
        --stdout) stdout=$2; shift 2;;
        *) break;;
    esac
done
[ $# -ge 1 ] || { echo "usage: run-under-wine.sh [--display] [--native DLL]... [--stdout FILE] EXE [ARGS...]" >&2; exit 2; }
[ -n "${WINEPREFIX:-}" ] || { echo "run-under-wine: WINEPREFIX is not set" >&2; exit 2; }

skip() {
    echo "skipped: $* (ThirdParty/install-packages.sh installs it)"
    exit 77
}
command -v wine >/dev/null || skip "wine is not installed (Debian packages wine, wine64)"
[ "$display" -eq 0 ] || command -v Xvfb >/dev/null || skip "Xvfb is not installed (Debian package xvfb)"

# Wine's Mono and Gecko installers are not wanted (mscoree, mshtml disabled).
export WINEDLLOVERRIDES="mscoree,mshtml=${native:+;$native=n}"
export WINEDEBUG=${WINEDEBUG:--all}
work=$(mktemp -d)
xvfb_pid=""
finish() {
    # The wineserver would outlive the program by a few seconds, with its processes on this run's
    # display; the tests sharing the prefix run one at a time (RESOURCE_LOCK), so it is stopped.
    wineserver -k 2>/dev/null || true
    if [ -n "$xvfb_pid" ]; then
        kill "$xvfb_pid" 2>/dev/null || true
        wait "$xvfb_pid" 2>/dev/null || true
    fi
    rm -rf "$work"
}
trap finish EXIT

if [ ! -f "$WINEPREFIX/system.reg" ]; then
    start=$(date +%s%N)
    if ! wine wineboot --init </dev/null >"$work/wineboot.log" 2>&1; then
        cat "$work/wineboot.log"
        echo "run-under-wine: making the wine prefix $WINEPREFIX failed" >&2
        exit 1
    fi
    echo "run-under-wine: made the wine prefix $WINEPREFIX in $((($(date +%s%N) - start) / 1000000)) ms"
fi

if [ "$display" -eq 1 ]; then
    # -displayfd: Xvfb picks a free display number and writes it once it accepts connections.
    Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>"$work/display" \
        </dev/null >"$work/xvfb.log" 2>&1 &
    xvfb_pid=$!
    for _ in $(seq 200); do
        [ -s "$work/display" ] && break
        kill -0 "$xvfb_pid" 2>/dev/null || { cat "$work/xvfb.log"; echo "run-under-wine: Xvfb did not start" >&2; exit 1; }
        sleep 0.05
    done
    [ -s "$work/display" ] || { echo "run-under-wine: Xvfb gave no display in 10 s" >&2; exit 1; }
    export DISPLAY=":$(head -n1 "$work/display")"
else
    unset DISPLAY
fi

status=0
wine "$@" </dev/null >"$work/out" 2>"$work/err" || status=$?
if [ -n "$stdout" ]; then
    tr -d '\r' <"$work/out" >"$stdout"
else
    tr -d '\r' <"$work/out"
fi
cat "$work/err" >&2
exit "$status"
