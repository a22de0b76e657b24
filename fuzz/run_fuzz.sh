#!/usr/bin/env bash
# Runs fuzz_decode for a bounded time from a fresh seed corpus.
# Usage: run_fuzz.sh FUZZER MAKE_CORPUS SOURCE_DIR WORK_DIR SECONDS
set -euo pipefail
fuzzer=$1; make_corpus=$2; src=$3; work=$4; seconds=$5
rm -rf "$work"; mkdir -p "$work/corpus" "$work/artifacts"
"$make_corpus" "$work/seeds" "$src"
echo "seeds: $(ls "$work/seeds" | wc -l) files"
# -malloc_limit_mb: a count field that makes decode allocate > 256 MB is a bug.
set +e
"$fuzzer" "$work/corpus" "$work/seeds" -max_total_time="$seconds" -rss_limit_mb=1024 -malloc_limit_mb=256 \
  -timeout=10 -max_len=8192 -print_final_stats=1 -artifact_prefix="$work/artifacts/" 2>"$work/fuzz.log"
rc=$?
set -e
grep -E "^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|stat::peak_rss" "$work/fuzz.log" | tail -4
if [ $rc != 0 ]; then
  tail -40 "$work/fuzz.log"
  echo "FAIL: fuzz_decode exited $rc; reproducer in $work/artifacts/"
  exit 1
fi
echo "ok: no crash in ${seconds} s"
