#!/usr/bin/env bash
# sph_bench_tables.sh BIN: sph_bench on a tiny channel on one and two threads
# with --phases prints a row of the main table per thread count and a row
# of the phase table per thread, whose numbers are consistent: positive
# rates and rebuild costs, no negative phase, the rows' phase timed, the
# halo swap only on several threads, and the phases within the whole
# rebuild. Bad options exit 2 naming the option or the key.
set -euo pipefail
bin=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
OMP_NUM_THREADS=2 "$bin/sph_bench" --sizes 600 --threads 1,2 --seconds 0.3 --case poiseuille --phases > "$tmp/out"
cat "$tmp/out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# Main table: | case | particles | ... | threads (7) | ... | updates/s (9) | ... | one rebuild / step (16) |
main=$(awk -F'|' '$2 ~ /poiseuille/ && NF == 20' "$tmp/out")
[ "$(echo "$main" | wc -l)" -eq 2 ] || fail "main table: wanted 2 rows, got: $main"
echo "$main" | awk -F'|' '{ if (!($9 + 0 > 0) || !($16 + 0 > 0)) { print "bad row:", $0; bad = 1 } } END { exit bad }' ||
  fail "main table: a rate or rebuild cost not positive"

# Phase table: | case | particles | threads | thread | 8 phases (6-13) | all phases (14) | whole rebuild (15) |
phases=$(awk -F'|' '$2 ~ /poiseuille/ && NF == 16' "$tmp/out")
[ "$(echo "$phases" | awk -F'|' '{ printf "%d/%d ", $4, $5 }')" = "1/0 2/0 2/1 " ] ||
  fail "phase table: wanted rows for threads/thread 1/0 2/0 2/1, got: $phases"
echo "$phases" | awk -F'|' '{
  for (k = 6; k <= 13; ++k) if ($k + 0 < 0) { print "negative phase", k - 5, $0; bad = 1 }
  if (!($13 + 0 > 0)) { print "rows not timed:", $0; bad = 1 }
  if (($4 + 0 > 1) != ($10 + 0 > 0)) { print "halos on", $4, "threads:", $10, $0; bad = 1 }
  if ($14 + 0 > $15 + 0.1) { print "phases", $14, "over the whole rebuild", $15; bad = 1 }
} END { exit bad }' || fail "phase table: inconsistent"

# Bad input: exit 2, naming what was wrong.
expect_error() {
  local want=$1; shift
  set +e
  "$bin/sph_bench" --sizes 600 --threads 1 --seconds 0.1 --case poiseuille "$@" > "$tmp/err" 2>&1
  local code=$?
  set -e
  if [ $code -ne 2 ] || ! grep -qF -- "$want" "$tmp/err"; then
    fail "sph_bench $*: exit $code, wanted 2 and '$want'; got: $(cat "$tmp/err")"
  else
    echo "ok: sph_bench $* -> $(head -1 "$tmp/err")"
  fi
}
expect_error "--skin" --skin thick
expect_error "no_such_key" --set sph.no_such_key=1
expect_error "usage" --phase
[ $fails -eq 0 ] && echo "all ok"
exit $((fails > 0))
