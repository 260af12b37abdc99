#!/usr/bin/env bash
# The style checks must refuse a misformatted file, a file over 1,000 lines and a function over
# 200 lines, and pass the same tree without them.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
cp "$here/../../.clang-format" "$tree/"
mkdir -p "$tree/runtime/core"
printf 'namespace kage {\n\nint answer() {\n    return 42;\n}\n\n} // namespace kage\n' >"$tree/runtime/core/Good.cpp"
fail=0
"$here/check-format.sh" "$tree" >/dev/null || { echo "self-test: a formatted file was refused"; fail=1; }
python3 "$here/check-sizes.py" "$tree" >/dev/null || { echo "self-test: a small file was refused"; fail=1; }

printf 'int  answer( ){return 42;}\n' >"$tree/runtime/core/Bad.cpp"
out=$("$here/check-format.sh" "$tree") && { echo "self-test: a misformatted file passed"; fail=1; }
grep -q 'runtime/core/Bad.cpp' <<<"$out" || { echo "self-test: the misformatted file was not named: $out"; fail=1; }
rm "$tree/runtime/core/Bad.cpp"

{ echo 'int longFunction(int x) {'; for i in $(seq 1 205); do echo "    x += $i;"; done; echo '    return x;'; echo '}'; } >"$tree/runtime/core/Long.cpp"
out=$(python3 "$here/check-sizes.py" "$tree") && { echo "self-test: a 208-line function passed"; fail=1; }
grep -q 'Long.cpp:1: a function of 208 lines' <<<"$out" || { echo "self-test: wrong report: $out"; fail=1; }
rm "$tree/runtime/core/Long.cpp"

for i in $(seq 1 1001); do echo "// line $i"; done >"$tree/runtime/core/Big.h"
out=$(python3 "$here/check-sizes.py" "$tree") && { echo "self-test: a 1,001-line file passed"; fail=1; }
grep -q 'Big.h: 1001 lines' <<<"$out" || { echo "self-test: wrong report: $out"; fail=1; }

[ $fail -eq 0 ] && echo "self-test: the style checks refuse each broken case"
exit $fail
