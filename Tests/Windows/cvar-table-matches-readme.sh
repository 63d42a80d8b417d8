#!/usr/bin/env bash
# cvar-table-matches-readme.sh README EXE: the Windows build's hbao_cvar_table, run under wine,
# prints exactly the console-variable table that README.md holds between its cvar-table markers
# (the Linux build's is checked against the same table), so the plugin's variables, defaults,
# ranges and their printed numbers are the same on Windows. Exit 77 (skip) without wine.
set -euo pipefail
readme=$1 exe=$2
here=$(dirname "$(readlink -f "$0")")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -n '/<!-- cvar-table-begin/,/<!-- cvar-table-end/p' "$readme" | sed '1d;$d' >"$work/expected"
[ -s "$work/expected" ] || { echo "no cvar table between the markers of $readme" >&2; exit 1; }
status=0
bash "$here/run-under-wine.sh" --stdout "$work/printed" "$exe" || status=$?
[ "$status" -eq 0 ] || exit "$status"
if ! diff -u "$work/expected" "$work/printed"; then
    echo "FAIL: the Windows hbao_cvar_table prints another table than README.md (diff above)"
    exit 1
fi
echo "ok: $(wc -l <"$work/printed") lines, the same as README.md's table"
