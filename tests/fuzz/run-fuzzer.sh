#!/usr/bin/env bash
# Runs one libFuzzer target briefly from a copy of its seed corpus (the committed corpus is not
# modified). Crashes are kept in WORK/ for inspection. The run is reproducible: a fixed seed and a
# fixed number of inputs (KAGE_FUZZ_RUNS), with SECONDS only as a cap. For a longer hunt:
#   KAGE_FUZZ_RUNS=-1 run-fuzzer.sh FUZZER CORPUS WORK 600
#   run-fuzzer.sh FUZZER CORPUS_DIR WORK_DIR [SECONDS]
set -euo pipefail
fuzzer=$1 corpus=$2 work=$3 seconds=${4:-${KAGE_FUZZ_SECONDS:-120}} runs=${KAGE_FUZZ_RUNS:-100000}
rm -rf "$work" && mkdir -p "$work/corpus" "$work/artifacts"
cp -r "$corpus"/. "$work/corpus/"
"$fuzzer" -seed=1 -runs="$runs" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
    -artifact_prefix="$work/artifacts/" -print_final_stats=1 "$work/corpus" 2>"$work/log.txt" || {
    tail -n 60 "$work/log.txt"
    exit 1
}
grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "$work/log.txt" | tail -n 2
