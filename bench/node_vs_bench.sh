#!/usr/bin/env bash
# bench/node_vs_bench.sh: solver_node's end-to-end stepping rate against
# sph_bench's on the same case file, geometry and threads.
#
# sph_bench times Simulation::advance() alone (no I/O), the fastest of five
# segments; solver_node's particle_steps_per_s (its summary JSON) is
# particles x steps / the wall time of its whole loop, with the case file's
# publishing (state snapshots, diagnostics, the monitor's measures) over
# memq:// (in process: encoded and queued, no sockets). The ratio
# node / bench is what the node's I/O and bookkeeping cost; issue 13 asks
# for >= 0.95.
#
# Usage: bench/node_vs_bench.sh [--bin-dir DIR] [--threads N] [--repeat K] [CASE ...]
#   CASE: cylinder_lattice_re003 (default: that, poiseuille and cylinder_lattice)
# Each case runs K times (default 2), the two programs alternating; each
# program's fastest run is kept. Prints a Markdown table.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
bin_dir=${SPHLCM_BIN_DIR:-$repo/build/bin}
threads=1
repeat=2
cases=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --bin-dir) bin_dir=${2:?}; shift 2 ;;
    --threads) threads=${2:?}; shift 2 ;;
    --repeat) repeat=${2:?}; shift 2 ;;
    -h|--help) sed -n 2,17p "$0"; exit 0 ;;
    -*) echo "node_vs_bench.sh: unknown option $1" >&2; exit 2 ;;
    *) cases+=("$1"); shift ;;
  esac
done
[[ ${#cases[@]} -gt 0 ]] || cases=(cylinder_lattice_re003 poiseuille cylinder_lattice)
for b in solver_node sph_bench; do
  [[ -x $bin_dir/$b ]] || { echo "node_vs_bench.sh: $bin_dir/$b not found (build first: ./scripts/build)" >&2; exit 2; }
done
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
json() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }

# Simulated time of each case's node run: a few seconds of stepping, the
# case file's geometry (which the bench then poses too).
declare -A t_end=([cylinder_lattice_re003]=40 [poiseuille]=0.5 [cylinder_lattice]=1500 [couette]=0.5)
declare -A geometry=(
  [cylinder_lattice_re003]="geometry.spacing=2e-3"
  [cylinder_lattice]="geometry.spacing=2e-3"
  [poiseuille]="geometry.particles_across=50 geometry.particles_along=15"
  [couette]="geometry.particles_across=50 geometry.particles_along=15")

echo "| case | particles | threads | sph_bench particle-updates/s | solver_node particle-updates/s | node / bench |"
echo "|---|---|---|---|---|---|"
for c in "${cases[@]}"; do
  [[ -n ${t_end[$c]:-} ]] || { echo "node_vs_bench.sh: no t_end for case $c (add it to the script)" >&2; exit 2; }
  sets=(); for g in ${geometry[$c]}; do sets+=(--set "$g"); done
  # sph_bench poses PySPH's shape unless told (h = dx, leapfrog, no
  # regularisation): give it the case file's.
  OMP_NUM_THREADS=1 "$bin_dir/solver_node" --config "$repo/config/$c.yaml" --lcm-url memq:// --no-progress \
    "${sets[@]}" --set time.t_end=1e-9 --summary-json "$work/probe.json" >/dev/null
  sets+=(--set sph.h_over_dx="$(json "$work/probe.json" h_over_dx)" --set time.integrator="$(json "$work/probe.json" integrator)"
         --set sph.regularisation="$(json "$work/probe.json" regularisation)")
  best_b=0; best_n=0; n=0
  for ((k = 0; k < repeat; k++)); do
    row=$(OMP_NUM_THREADS=$threads "$bin_dir/sph_bench" --case "$c" --sizes 1 --threads "$threads" --seconds 3 "${sets[@]}" | tail -1)
    rate_b=$(awk -F'|' '{gsub(/ /, "", $9); print $9}' <<<"$row")
    OMP_NUM_THREADS=$threads "$bin_dir/solver_node" --config "$repo/config/$c.yaml" --lcm-url memq:// --no-progress \
      "${sets[@]}" --set time.t_end="${t_end[$c]}" --summary-json "$work/s.json" >/dev/null
    rate_n=$(json "$work/s.json" particle_steps_per_s); n=$(json "$work/s.json" particles)
    best_b=$(/usr/bin/python3 -c "print(max($best_b, $rate_b))"); best_n=$(/usr/bin/python3 -c "print(max($best_n, $rate_n))")
  done
  /usr/bin/python3 -c "print('| $c | $n | $threads | %.3g | %.3g | **%.3f** |' % ($best_b, $best_n, $best_n / $best_b))"
done
