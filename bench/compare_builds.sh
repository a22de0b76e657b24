#!/usr/bin/env bash
# bench/compare_builds.sh: how much faster one solver_node build is than
# another on the same run. Runs A and B alternately (--repeat times each,
# one thread unless OMP_NUM_THREADS is set, in-process memq://, nothing
# published between the first and last step) and prints each one's fastest
# wall time (the summary JSON's wall_s: the stepping loop) and A / B: above
# 1, B is faster. For changes measured one by one (docs/performance.md);
# pair it with tools/same_results.sh for what they change in the results.
#
# Usage: bench/compare_builds.sh [--repeat N] A/solver_node B/solver_node -- SOLVER_ARGS...
#   e.g. bench/compare_builds.sh old/bin/solver_node build/bin/solver_node -- \
#          --config config/poiseuille.yaml --set time.t_end=0.2
set -euo pipefail
repeat=5
usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; }
die() { echo "compare_builds.sh: error: $*" >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case $1 in
    --repeat) repeat=${2:?}; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) break ;;
  esac
done
[[ $repeat =~ ^[1-9][0-9]*$ ]] || die "--repeat must be a positive integer (got '$repeat')"
[[ $# -ge 3 && $3 == -- ]] || { usage >&2; exit 2; }
a=$1; b=$2; shift 3
for s in "$a" "$b"; do [[ -x $s ]] || die "$s: not an executable"; done
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
quiet=(--set output.state_every=1000000000 --set output.diagnostics_every=1000000000
       --set output.progress_period=1000000)
# wall SOLVER: one run's wall_s
wall() {
  local rc=0
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "$1" --lcm-url memq:// --no-progress --summary-json "$work/s.json" \
    "${args[@]}" "${quiet[@]}" >"$work/log" 2>&1 || rc=$?
  [[ $rc == 0 ]] || { tail -n 5 "$work/log" >&2; die "$1 failed (exit $rc)"; }
  python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); print(d["wall_s"], d["steps"], d["particles"])' "$work/s.json"
}
args=("$@")
best_a=""; best_b=""
for ((i = 0; i < repeat; i++)); do
  out_a=$(wall "$a"); out_b=$(wall "$b")  # a failed run exits here with its error
  read -r wa steps_a n_a <<<"$out_a"
  read -r wb steps_b n_b <<<"$out_b"
  [[ $steps_a == "$steps_b" && $n_a == "$n_b" ]] || die "A and B ran different runs ($steps_a vs $steps_b steps, $n_a vs $n_b particles)"
  best_a=$(python3 -c "print(min(float('${best_a:-inf}'), $wa))")
  best_b=$(python3 -c "print(min(float('${best_b:-inf}'), $wb))")
done
python3 -c "
a, b = $best_a, $best_b
print(f'particles $n_a, steps $steps_a, fastest of $repeat: A {a:.4g} s, B {b:.4g} s, A / B = {a / b:.3f}')"
