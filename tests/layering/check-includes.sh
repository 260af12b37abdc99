#!/usr/bin/env bash
# The include arrows of ARCHITECTURE.md: no Qt/VTK/editor include under runtime/, GLFW only in
# runtime/app, no widget or VTK include in editor/model, tinyxml2/libxml2 only in runtime/io,
# OpenMesh/tinygltf only in runtime/geometry, CGAL only in runtime/cutting, Bullet only in
# runtime/physics, Recast/Detour only in runtime/navigation, Lua only in runtime/script,
# OpenAL only in runtime/audio; and no layer includes a layer above it.
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
fail=0
report() { echo "layering: $1"; fail=1; }
sources() { find "$@" -type f \( -name '*.h' -o -name '*.hpp' -o -name '*.cpp' -o -name '*.cc' \) 2>/dev/null; }

hits=$(sources runtime | xargs -r grep -nE '#include *(<(Q[A-Z][A-Za-z]*|Qt[A-Za-z]+/)|[<"](vtk[A-Za-z0-9]+\.h|QVTK|editor/))' )
[ -n "$hits" ] && report "runtime/ includes Qt, VTK or editor headers:"$'\n'"$hits"
hits=$(sources runtime | grep -v '^runtime/app/' | xargs -r grep -nE '#include *[<"]GLFW/')
[ -n "$hits" ] && report "GLFW outside runtime/app:"$'\n'"$hits"
if [ -d editor/model ]; then
    hits=$(sources editor/model | xargs -r grep -nE '#include *[<"](vtk|QVTK|QWidget|QtWidgets|QMainWindow|QDialog)')
    [ -n "$hits" ] && report "editor/model includes widgets or VTK:"$'\n'"$hits"
fi
check_private() { # pattern allowed-folder description
    local hits
    hits=$(sources runtime editor | grep -v "^$2/" | xargs -r grep -nE "#include *[<\"]($1)")
    [ -n "$hits" ] && report "$3 outside $2:"$'\n'"$hits"
}
check_private 'tinyxml2|libxml/' runtime/io "tinyxml2/libxml2"
check_private 'OpenMesh/|tiny_gltf|tinygltf/' runtime/geometry "OpenMesh/tinygltf"
check_private 'CGAL/' runtime/cutting "CGAL"
check_private 'btBulletDynamicsCommon|bullet/|BulletCollision|BulletDynamics' runtime/physics "Bullet"
check_private 'Recast|Detour' runtime/navigation "Recast/Detour"
check_private 'lua\.h|lauxlib|lualib|lua5' runtime/script "Lua"
check_private 'AL/' runtime/audio "OpenAL"

# Layer order: a runtime layer may include only layers listed before it.
layers=(core io scene geometry cutting physics navigation ai audio script render gameplay engine app)
for ((i = 0; i < ${#layers[@]}; i++)); do
    layer=${layers[$i]}
    [ -d "runtime/$layer" ] || continue
    for ((j = i + 1; j < ${#layers[@]}; j++)); do
        upper=${layers[$j]}
        hits=$(sources "runtime/$layer" | xargs -r grep -nE "#include *\"runtime/$upper/")
        [ -n "$hits" ] && report "runtime/$layer includes the higher layer runtime/$upper:"$'\n'"$hits"
    done
done
[ $fail -eq 0 ] && echo "layering: all include arrows point down"
exit $fail
