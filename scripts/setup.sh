#!/usr/bin/env bash
# Installs the Debian packages in scripts/debian-packages.txt that are missing (idempotent), then
# configures and builds Kage with CMake, Ninja and ccache.
#   scripts/setup.sh [PRESET]      PRESET: default (release with debug info), sanitize, fuzz
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
preset=${1:-default}

wanted=$(grep -v '^\s*#' "$here/scripts/debian-packages.txt" | sed 's/\s.*//' | grep -v '^$')
missing=()
for package in $wanted; do
    status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
    [ "$status" = "install ok installed" ] || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "kage setup: installing ${#missing[@]} Debian package(s): ${missing[*]}"
    sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $sudo apt-get update -q
    $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/ccache}
# Paths relative to the checkout and no working-directory hash: a fresh clone reuses the cache.
export CCACHE_BASEDIR="$here" CCACHE_NOHASHDIR=1
ccache --max-size=8G >/dev/null 2>&1 || true
cd "$here"
cmake --preset "$preset" >/dev/null
if [ "$preset" = fuzz ]; then
    cmake --build --preset fuzz --target kage_fuzzers   # the fuzz build needs only the fuzzers
else
    cmake --build --preset "$preset"
fi
