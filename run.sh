#!/usr/bin/env bash
# Set up (install missing Debian packages, configure, build) and open Kage on the bundled demo.
# Until Kage Studio exists this plays the demo headless and prints its report.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
"$here/scripts/setup.sh" default
if [ -x "$here/build/default/bin/kage-studio" ]; then
    exec "$here/build/default/bin/kage-studio" "$@"
fi
exec "$here/build/default/bin/kage" play "$here/projects/SilenceOfNight" --headless --ticks 600 --report json
