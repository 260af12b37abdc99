#!/usr/bin/env bash
# The layering check must refuse what the levels forbid: a widget in editor/model, the AI in
# runtime/render (included or linked), a library outside its wrapper, the engine linked by the
# studio model; and pass the same tree without them.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree/runtime/render" "$tree/runtime/ai" "$tree/editor/model" "$tree/runtime/scene"
printf '#include "runtime/scene/Entity.h"\n#include <QString>\n' >"$tree/editor/model/Good.cpp"
printf '#include "runtime/scene/Entity.h"\n' >"$tree/runtime/render/Good.cpp"
"$here/check-includes.sh" "$tree" >/dev/null || { echo "self-test: a clean tree was refused"; exit 1; }
fail=0
expect_refused() { # file contents message
    mkdir -p "$tree/$(dirname "$1")"
    printf '%b' "$2" >"$tree/$1"
    out=$("$here/check-includes.sh" "$tree")
    if [ $? -eq 0 ] || ! grep -q "$3" <<<"$out"; then
        echo "self-test: $1 was not refused with '$3'"; echo "$out"; fail=1
    fi
    rm "$tree/$1"
}
expect_refused editor/model/Bad.cpp '#include <QWidget>\n' 'editor/model may use QtCore only, not QWidget'
expect_refused runtime/render/Bad.cpp '#include "runtime/ai/Agent.h"\n' 'runtime/render may not include runtime/ai'
expect_refused runtime/ai/Bad.cpp '#include <btBulletDynamicsCommon.h>\n' 'belongs to runtime/physics only'
expect_refused runtime/scene/Bad.cpp '#include <vtkActor.h>\n' 'runtime/scene may not include VTK'
expect_refused runtime/newlayer/Bad.cpp '#include "runtime/core/Error.h"\n' 'has no row'
expect_refused runtime/render/CMakeLists.txt 'kage_library(kage_render SOURCES Good.cpp PUBLIC kage_scene kage_ai)\n' 'kage_render links kage_ai (runtime/ai)'
expect_refused editor/model/CMakeLists.txt 'kage_library(kage_studio_model SOURCES Good.cpp PUBLIC kage_engine)\n' 'kage_studio_model links kage_engine'
[ $fail -eq 0 ] && echo "self-test: the layering check refuses every forbidden include and link"
exit $fail
