#!/usr/bin/env bash
# Set up (install missing Debian packages, configure, build) and run every test.
#   ./test.sh              the whole suite: unit, io, e2e, editor (under xvfb-run), then the
#                          libFuzzer targets briefly (clang build)
#   ./test.sh --sanitize   the runtime and the studio built with AddressSanitizer +
#                          UndefinedBehaviorSanitizer, every test with leak detection
#   ./test.sh -L LABEL     only tests with that CTest label (unit, io, ai, geometry, fuzz, bench, e2e, ...)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
preset=default
ctest_args=()
while [ $# -gt 0 ]; do
    case "$1" in
        --sanitize) preset=sanitize ;;
        *) ctest_args+=("$1") ;;
    esac
    shift
done

"$here/scripts/setup.sh" "$preset"

if [ "$preset" = sanitize ]; then
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:detect_odr_violation=0"
    export LSAN_OPTIONS="suppressions=$here/tests/lsan-system.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
fi

# GUI tests need a real X server (VTK renders black offscreen); one server serves the whole run.
status=0
run_ctest() {
    xvfb-run -a -s "-screen 0 1600x1000x24" \
        ctest --test-dir "$here/build/$preset" --output-on-failure -j2 --timeout 1800 "$@" || status=$?
}
run_ctest "${ctest_args[@]}"

if [ "$preset" = default ] && [ ${#ctest_args[@]} -eq 0 ] && [ $status -eq 0 ]; then
    echo "== libFuzzer targets (clang build) =="
    "$here/scripts/setup.sh" fuzz
    ctest --test-dir "$here/build/fuzz" --output-on-failure -j2 --timeout 600 -L fuzz || status=$?
fi
exit $status
