#!/usr/bin/env bash
# Whether two solver_node binaries give bit-identical runs: each of a list of
# case setups (every case file, and variants that reach the other kernels,
# pressure-gradient forms, walls, density methods, the gradient correction
# and the implicit viscous step) runs a few dozen steps with both, and the
# particle arrays of the last checkpoint (x, y, u, v, rho, m) and the
# summaries (errors, density variation, residuals; not the run id or the
# timings) must match byte for byte. For changes meant to move only where
# values come from (docs/performance.md). One thread, one run at a time.
# A setup that differs prints the largest relative difference of its
# summaries' numbers, to tell round-off from a real change.
#   tools/same_results.sh BEFORE/solver_node AFTER/solver_node
set -uo pipefail
[ $# -eq 2 ] || { echo "usage: $0 SOLVER_NODE_A SOLVER_NODE_B" >&2; exit 2; }
a=$(realpath "$1"); b=$(realpath "$2")
cd "$(dirname "$0")/.." || exit 2
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
# A checkpoint's header (run id, start time, t, dt, max |a|: its first 64
# bytes) and trailing checksum differ between any two runs; the skin and the
# arrays follow.
body() { tail -c +65 "$1" | head -c -8; }
summary() { grep -v '"run_id"\|"wall_s"\|_per_s"' "$1"; }
fail=0
while read -r name cfg sets; do
  for side in a b; do
    bin=$a; [ $side = b ] && bin=$b
    d=$work/$side-$name; mkdir -p "$d"
    # shellcheck disable=SC2086  # $sets: the setup's --set options, split on purpose
    OMP_NUM_THREADS=1 nice -n 5 "$bin" --config "config/$cfg.yaml" --lcm-url memq:// --no-progress \
      --checkpoint-dir "$d" --summary-json "$d/s.json" --set output.checkpoint_every=40 $sets >"$d/log" 2>&1
  done
  if [ -s "$work/a-$name/checkpoint.bin" ] &&
     cmp -s <(body "$work/a-$name/checkpoint.bin") <(body "$work/b-$name/checkpoint.bin") &&
     cmp -s <(summary "$work/a-$name/s.json") <(summary "$work/b-$name/s.json"); then
    echo "identical: $name"
  else
    # How far apart: the largest relative difference of the summaries'
    # numbers (round-off, or a real change?).
    echo "DIFFER: $name (largest relative difference of the summaries' numbers: $(python3 - "$work/a-$name/s.json" "$work/b-$name/s.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
skip = {"run_id", "wall_s"}
worst, key = 0.0, "-"
for k, va in a.items():
    vb = b.get(k)
    if k in skip or k.endswith("_per_s") or not isinstance(va, (int, float)) or not isinstance(vb, (int, float)):
        continue
    d = abs(va - vb) / max(abs(va), abs(vb), 1e-300)
    if d > worst:
        worst, key = d, k
print(f"{worst:.2e} in {key}")
PY
))"; fail=1
  fi
done <<'LIST'
poiseuille poiseuille --set time.t_end=0.02
poiseuille_pysph poiseuille --set time.t_end=0.02 --set sph.h_over_dx=1 --set time.integrator=leapfrog
poiseuille_continuity_morris poiseuille --set time.t_end=0.02 --set sph.density=continuity --set sph.wall=morris --set sph.gradient_correction=none
poiseuille_implicit poiseuille --set time.t_end=0.1 --set time.viscous=implicit
lattice cylinder_lattice --set time.t_end=60
lattice_re003 cylinder_lattice_re003 --set time.t_end=2
re003_wendland_symmetric_plain cylinder_lattice_re003 --set time.t_end=2 --set sph.regularisation=none --set sph.kernel=wendland_c2 --set sph.pressure_gradient=symmetric
re003_wendland cylinder_lattice_re003 --set time.t_end=2 --set sph.kernel=wendland_c2
re003_wendland_continuity cylinder_lattice_re003 --set time.t_end=2 --set sph.kernel=wendland_c2 --set sph.density=continuity
re003_wendland_symmetric_morris cylinder_lattice_re003 --set time.t_end=2 --set sph.kernel=wendland_c2 --set sph.pressure_gradient=symmetric --set sph.wall=morris
re003_difference_corrected cylinder_lattice_re003 --set time.t_end=2 --set sph.pressure_gradient=difference --set sph.gradient_correction=bonet_lok
re003_wendland_corrected_implicit cylinder_lattice_re003 --set time.t_end=4 --set sph.kernel=wendland_c2 --set sph.gradient_correction=bonet_lok --set time.viscous=implicit
couette couette --set time.t_end=0.2
taylor_green taylor_green --set time.t_end=0.05
cavity cavity --set time.t_end=0.05
cavity_stokes cavity_stokes --set time.t_end=0.02
custom_channel_cylinder custom_channel_cylinder --set time.t_end=0.05
custom_random_cylinders custom_random_cylinders --set time.t_end=0.05
LIST
exit $fail
