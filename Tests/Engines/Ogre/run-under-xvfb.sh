#!/usr/bin/env bash
# Runs a command on an Xvfb display of its own: a free display number, the server started and
# stopped by its PID (also when the command fails or the script is interrupted), the command's
# exit status passed on. OGRE's GL3Plus render system needs GLX, so it needs an X display.
#   run-under-xvfb.sh COMMAND [ARGS...]
set -uo pipefail
xvfb=$(command -v Xvfb) || { echo "run-under-xvfb.sh: Xvfb not found (Debian: xvfb)" >&2; exit 2; }

display=""
for n in $(seq 90 189); do
    # A display whose lock file or socket exists is someone else's.
    if [ ! -e "/tmp/.X${n}-lock" ] && [ ! -e "/tmp/.X11-unix/X${n}" ]; then
        "$xvfb" ":${n}" -screen 0 1024x768x24 -nolisten tcp -noreset >/dev/null 2>&1 &
        pid=$!
        for _ in $(seq 1 100); do
            [ -e "/tmp/.X11-unix/X${n}" ] && break
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.05
        done
        if [ -e "/tmp/.X11-unix/X${n}" ] && kill -0 "$pid" 2>/dev/null; then
            display=":${n}"
            break
        fi
        # Another process took that number between the check and the start: try the next.
        kill "$pid" 2>/dev/null
        wait "$pid" 2>/dev/null
    fi
done
if [ -z "$display" ]; then
    echo "run-under-xvfb.sh: no Xvfb display could be started on :90-:189" >&2
    exit 2
fi
stop() {
    kill "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
}
trap stop EXIT
trap 'exit 130' INT TERM
DISPLAY="$display" "$@"
