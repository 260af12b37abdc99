#!/usr/bin/env bash
# Set up (install missing Debian packages, configure, build) and open Kage Studio on the bundled
# demo. Without a display (or before the studio is built) it plays the demo headless and prints
# the engine's report instead.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
"$here/scripts/setup.sh" default
studio="$here/build/default/bin/kage-studio"
if [ -x "$studio" ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
    exec "$studio" "$@"
fi
[ -x "$studio" ] && echo "kage: no display; playing the demo headless instead of opening Kage Studio" >&2
exec "$here/build/default/bin/kage" play "$here/projects/SilenceOfNight" --headless --ticks 600 --report json
