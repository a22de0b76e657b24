#!/usr/bin/env bash
# bench/vs_pysph.sh: our solver against Debian's PySPH 1.0b1 (python3-pysph),
# running PySPH's own shipped examples unmodified (poiseuille,
# lattice_cylinders) next to solver_node on the same particle count, kernel,
# h/dx and number of steps (throughput), and on the same physical Poiseuille
# problem (time to a 1 % L2 error against the steady profile, ours with the
# explicit and with the implicit viscous step, the latter also with PySPH's
# own sound speed, and each over PySPH's).
#
# Usage: bench/vs_pysph.sh [options]
#   --bin-dir DIR           our binaries (solver_node); default $SPHLCM_BIN_DIR,
#                           else build/bin under the repository root
#   --work-dir DIR          scratch space: a fresh mktemp directory is made inside
#                           DIR and removed at exit (default: under $TMPDIR or /tmp)
#   --keep                  keep the scratch directory (its path is printed)
#   --steps-poiseuille N    steps of the Poiseuille throughput runs (default 3000)
#   --steps-lattice N       steps of the cylinder-lattice throughput runs (default 600)
#   --repeat N              timed runs per code, case and thread count; the fastest
#                           is reported (default 1)
#   --threads "1 2"         thread counts of the throughput runs (default "1 2";
#                           1 = PySPH's serial build, >1 = PySPH --openmp)
#   --tts-t-end S           simulated time of the time-to-solution runs (default 60)
#   --tts-every N           snapshot/dump interval of those runs in PySPH steps (default 72)
#   --threshold X           L2 error threshold (default 0.01)
#   --skip-throughput, --skip-tts
#   -h, --help
# Environment: OMP_NUM_THREADS is set explicitly for every run; PYSPH_PYTHON
# (default /usr/bin/python3, the Debian interpreter that has pysph).
#
# Needs: python3-pysph (installed with apt-get when missing, as root),
# python3-h5py, python3-matplotlib (the examples' post-processing imports it),
# lcm-logger (liblcm-bin) for the time-to-solution runs; our logs are read with
# the sphlcm package from the build (build/lib/python).
# Network: our throughput runs use --lcm-url memq:// (in-process, no traffic);
# the time-to-solution run records SPH_STATE with lcm-logger over
# udpm://239.255.76.67:7667?ttl=0 inside a private network namespace
# (unshare -n, as root), else on the host with ttl=0 and a random port.
# PySPH's examples open no sockets unless asked (--xml-rpc/--multiproc).
# Timed runs never overlap. Takes about 6-8 minutes on the 2-core machine
# (the very first run also compiles PySPH's Cython, ~1 minute more).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)
helper="$here/pysph/vs_pysph.py"

bin_dir=${SPHLCM_BIN_DIR:-$repo/build/bin}
work_parent=${TMPDIR:-/tmp}
keep=0
steps_p=3000
steps_l=600
threads_list="1 2"
repeat=1
tts_t_end=60
tts_every=72
threshold=0.01
do_tp=1
do_tts=1
python=${PYSPH_PYTHON:-/usr/bin/python3}
run_timeout=3600   # s, per run: a hung run fails the script instead of blocking it

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; }
die() { echo "vs_pysph.sh: error: $*" >&2; exit 1; }

while [[ $# -gt 0 ]]; do
  case $1 in
    --bin-dir) bin_dir=${2:?}; shift 2 ;;
    --work-dir) work_parent=${2:?}; shift 2 ;;
    --keep) keep=1; shift ;;
    --steps-poiseuille) steps_p=${2:?}; shift 2 ;;
    --steps-lattice) steps_l=${2:?}; shift 2 ;;
    --threads) threads_list=${2:?}; shift 2 ;;
    --repeat) repeat=${2:?}; shift 2 ;;
    --tts-t-end) tts_t_end=${2:?}; shift 2 ;;
    --tts-every) tts_every=${2:?}; shift 2 ;;
    --threshold) threshold=${2:?}; shift 2 ;;
    --skip-throughput) do_tp=0; shift ;;
    --skip-tts) do_tts=0; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "vs_pysph.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
  esac
done
for v in "$steps_p" "$steps_l" "$tts_every" "$repeat"; do
  [[ $v =~ ^[1-9][0-9]*$ ]] || die "step counts and --repeat must be positive integers (got '$v')"
done
for t in $threads_list; do [[ $t =~ ^[1-9][0-9]*$ ]] || die "--threads: bad thread count '$t'"; done
[[ $tts_t_end =~ ^[0-9.eE+-]+$ ]] || die "--tts-t-end: not a number: $tts_t_end"

bin_dir=$(cd "$bin_dir" 2>/dev/null && pwd) || die "--bin-dir: no such directory (build first: ./scripts/build)"
solver="$bin_dir/solver_node"
[[ -x $solver ]] || die "$solver not found or not executable (build it: ./scripts/build, or pass --bin-dir)"
for f in config/poiseuille.yaml config/cylinder_lattice.yaml; do
  [[ -f $repo/$f ]] || die "$repo/$f missing"
done
[[ -f $helper ]] || die "$helper missing"

# ------------------------------------------------------------------ packages
pkg_installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
need_pkgs=()
for p in python3-pysph python3-h5py python3-matplotlib; do pkg_installed "$p" || need_pkgs+=("$p"); done
if [[ $do_tts == 1 ]]; then
  command -v lcm-logger >/dev/null || need_pkgs+=(liblcm-bin)
fi
if [[ ${#need_pkgs[@]} -gt 0 ]]; then
  [[ $(id -u) == 0 ]] || die "missing Debian packages ${need_pkgs[*]}; install them (apt-get install ${need_pkgs[*]}) or run as root"
  echo "vs_pysph.sh: installing ${need_pkgs[*]} with apt-get" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -q "${need_pkgs[@]}" >&2 ||
    { apt-get update -q >&2 && apt-get install -y -q "${need_pkgs[@]}" >&2; } ||
    die "apt-get install ${need_pkgs[*]} failed"
fi
[[ -x $python ]] || die "$python not found (set PYSPH_PYTHON to Debian's python3)"
"$python" -c 'import pysph, numpy, h5py, pysph.solver.utils' 2>/dev/null ||
  die "$python cannot import pysph/numpy/h5py (python3-pysph installed for another interpreter?)"
pysph_version=$("$python" -c 'import pysph; print(pysph.__version__)')
command -v timeout >/dev/null || die "timeout (coreutils) not found"

# ------------------------------------------------------------------ scratch
mkdir -p "$work_parent" || die "cannot create $work_parent"
work=$(mktemp -d "$work_parent/vs_pysph.XXXXXX") || die "mktemp in $work_parent failed"
cleanup() {
  local rc=$?
  if [[ $keep == 1 ]]; then echo "vs_pysph.sh: kept $work" >&2; else rm -rf "$work"; fi
  exit $rc
}
trap cleanup EXIT
trap 'echo "vs_pysph.sh: failed at line $LINENO: $BASH_COMMAND" >&2' ERR
trap 'exit 130' INT TERM
cd "$work"
start_all=$(date +%s)
# How busy the CPUs are right now, in cores: the non-idle share of /proc/stat
# ticks over 2 s, times the core count (the load average would still count
# whatever ran in the minute before).
cores_busy() {
  local a b
  read -r -a a < <(head -1 /proc/stat); sleep 2; read -r -a b < <(head -1 /proc/stat)
  local total=0 idle=$(( (b[4] + b[5]) - (a[4] + a[5]) ))
  for i in 1 2 3 4 5 6 7 8; do total=$(( total + b[i] - a[i] )); done
  calc "round($(nproc) * ($total - $idle) / max($total, 1), 2)"
}

py() { "$python" "$helper" "$@"; }
json() { "$python" -c 'import json,sys; d=json.load(open(sys.argv[1])); [d:=d[k] for k in sys.argv[2].split(".")]; print(d)' "$1" "$2"; }
calc() { "$python" -c "import math; print($1)"; }
fmt() { "$python" -c "import sys; print(format(float(sys.argv[1]), sys.argv[2]))" "$1" "$2"; }
log_tail() { echo "--- last lines of $1:" >&2; tail -n 25 "$1" >&2 || true; }
busy_start=$(cores_busy)

# run_logged LOG cmd...: run with a timeout, fail with the log's tail on error.
run_logged() {
  local log=$1; shift
  local rc=0
  timeout --foreground --signal=INT --kill-after=30 "$run_timeout" "$@" >"$log" 2>&1 || rc=$?
  if [[ $rc != 0 ]]; then
    log_tail "$log"
    die "run failed (exit $rc): $*"
  fi
}

# ------------------------------------------------------------------ PySPH
# pysph EXAMPLE THREADS DIR args...: one run of a shipped example.
pysph() {
  local ex=$1 th=$2 dir=$3; shift 3
  local omp=()
  [[ $th -gt 1 ]] && omp=(--openmp)
  rm -rf "$dir"
  OMP_NUM_THREADS=$th run_logged "$dir.log" "$python" -m "pysph.examples.$ex" "${omp[@]}" -d "$dir" "$@"
}

echo "vs_pysph.sh: PySPH $pysph_version, solver $solver, scratch $work" >&2
echo "vs_pysph.sh: first runs of PySPH's examples (Cython compile of the serial and OpenMP builds, cached in ~/.pysph)" >&2
declare -A P   # PySPH parameter JSON files per example
for ex in poiseuille lattice_cylinders; do
  kind=channel; [[ $ex == lattice_cylinders ]] && kind=lattice
  [[ $do_tp == 0 && $kind == lattice ]] && continue
  # Serial, with output: its first dump and log give the run's parameters.
  pysph "$ex" 1 "$work/warm-$ex-1" --max-steps 2 --pfreq 1000000000
  py pysph-params "$work/warm-$ex-1" --kind "$kind" --example "$ex" >"$work/params-$ex.json"
  P[$ex]="$work/params-$ex.json"
  if [[ $do_tp == 1 ]]; then
    for th in $threads_list; do
      [[ $th -gt 1 ]] || continue
      pysph "$ex" "$th" "$work/warm-$ex-omp" --max-steps 2 --disable-output -q
      break
    done
  fi
done

kernel_of() {  # PySPH kernel class -> our sph.kernel
  case $1 in
    QuinticSpline) echo quintic ;;
    WendlandQuintic) echo wendland_c2 ;;
    *) die "PySPH's example uses kernel $1, which our solver does not have" ;;
  esac
}

# ------------------------------------------------------------------ ours
# ours LOG SUMMARY args...: one solver_node run (memq://: nothing leaves the process).
ours() {
  local log=$1 summary=$2 th=$3; shift 3
  rm -f "$summary"
  OMP_NUM_THREADS=$th run_logged "$log" "$solver" --lcm-url memq:// --no-progress --summary-json "$summary" "$@"
  [[ -s $summary ]] || die "solver_node wrote no summary ($summary)"
  [[ $(json "$summary" status) == ok ]] || die "solver_node run not ok: $(json "$summary" status) ($summary)"
}
quiet_out=(--set output.state_every=1000000000 --set output.diagnostics_every=1000000000
           --set output.progress_period=1000000)

pp=${P[poiseuille]}
p_W=$(fmt "$(json "$pp" width)" .10g); p_nu=$(fmt "$(json "$pp" nu)" .10g)
p_F=$(fmt "$(json "$pp" body_force)" .10g); p_rho=$(fmt "$(json "$pp" rho0)" .10g)
p_rows=$(json "$pp" rows); p_cols=$(json "$pp" columns); p_total=$(json "$pp" total)
p_dt=$(json "$pp" dt); p_hdx=$(fmt "$(json "$pp" h_over_dx)" .6g); p_kernel=$(json "$pp" kernel)
p_c0=$(json "$pp" c0)
k_ours=$(kernel_of "$p_kernel")
pois_args=(--config "$repo/config/poiseuille.yaml"
  --set geometry.width="$p_W" --set geometry.particles_across="$p_rows"
  --set fluid.nu="$p_nu" --set fluid.rho0="$p_rho" --set forcing.body_force="$p_F"
  --set sph.kernel="$k_ours" --set sph.h_over_dx="$p_hdx" --set time.integrator=leapfrog)

# A fixed step no larger than PySPH's and inside our stability limit
# (0.25 h/c, 0.125 h^2/nu), less 1e-9 relative: PySPH's step is often
# exactly our limit, which rounding may put above it.
# t_end for exactly N steps of a fixed dt: (N - 1/2) dt, the last step is
# shortened to land on t_end. N dt itself can leave a sliver step from the
# rounding of t accumulated over many steps.
ours_dt() {  # DT_PYSPH H NU C (C = 0: no sound-speed limit known)
  calc "repr(min($1, 0.125 * $2**2 / $3, 0.25 * $2 / $4 if $4 > 0 else math.inf) * (1 - 1e-9))"
}

# The throughput rows pose PySPH's scheme where we have it (its examples run
# TVF: Adami, Hu & Adams's transport velocity with a background pressure,
# Adami walls, summation density, no kernel correction): our transport
# velocity with the relative EOS, Adami walls and no gradient correction, so
# both codes do the same work a step, whatever our case files ship.
tp_scheme=(--set sph.regularisation=transport_velocity --set sph.eos=relative --set sph.wall=adami
           --set sph.gradient_correction=none --set sph.density=summation)
tp_rows=()
geo_rows=()
if [[ $do_tp == 1 ]]; then
  # ---------------------------------------------------------------- Poiseuille
  # Count run (one short step) at PySPH's column count, then the column count
  # whose total (fluid + wall) is closest to PySPH's.
  ours "$work/count-p.log" "$work/count-p.json" 1 "${pois_args[@]}" \
    --set geometry.particles_along="$p_cols" --set time.t_end=1e-9 "${quiet_out[@]}"
  n0=$(json "$work/count-p.json" particles)
  along=$(calc "max(1, round($p_total * $p_cols / $n0))")
  ours "$work/count-p2.log" "$work/count-p2.json" 1 "${pois_args[@]}" \
    --set geometry.particles_along="$along" --set time.t_end=1e-9 "${quiet_out[@]}"
  n1=$(json "$work/count-p2.json" particles)
  c_ours_p=$(json "$work/count-p2.json" sound_speed)
  h_p=$(calc "$p_hdx * $p_W / $p_rows")
  dt_p=$(ours_dt "$p_dt" "$h_p" "$p_nu" "$c_ours_p")
  geo_rows+=("| poiseuille | $(json "$pp" fluid) + $((p_total - $(json "$pp" fluid))) = $p_total ($p_rows x $p_cols fluid, $(( (p_total - $(json "$pp" fluid)) / p_cols / 2 )) wall rows a side) | $n0 at $p_cols columns; **$(json "$work/count-p2.json" fluid_particles) + $((n1 - $(json "$work/count-p2.json" fluid_particles))) = $n1** at $along columns ($p_rows rows, $(( (n1/along - p_rows)/2 )) wall rows a side) |")

  # ---------------------------------------------------------------- lattice
  pl=${P[lattice_cylinders]}
  l_L=$(fmt "$(json "$pl" cell)" .10g); l_a=$(fmt "$(json "$pl" radius)" .10g)
  l_nu=$(fmt "$(json "$pl" nu)" .10g); l_F=$(fmt "$(json "$pl" body_force)" .10g)
  l_rho=$(fmt "$(json "$pl" rho0)" .10g); l_n=$(json "$pl" per_side); l_total=$(json "$pl" total)
  l_dt=$(json "$pl" dt); l_hdx=$(fmt "$(json "$pl" h_over_dx)" .6g)
  l_kernel=$(kernel_of "$(json "$pl" kernel)")
  lat_args=(--config "$repo/config/cylinder_lattice.yaml"
    --set geometry.cell="$l_L" --set geometry.radius="$l_a"
    --set fluid.nu="$l_nu" --set fluid.rho0="$l_rho" --set forcing.body_force="$l_F"
    --set sph.kernel="$l_kernel" --set sph.h_over_dx="$l_hdx" --set time.integrator=leapfrog)
  # Our lattice keeps only the cylinder's particles within the kernel support
  # of its surface, so at PySPH's spacing we have fewer; pick the particles
  # per side whose total is closest. (geometry.spacing, not particles_across:
  # the case file's spacing would override particles_across.)
  best_n=""; best_d=""; same_dx=""
  for ((n = l_n; n <= l_n + 20; n++)); do
    sp=$(calc "$l_L / $n")
    ours "$work/count-l.log" "$work/count-l.json" 1 "${lat_args[@]}" \
      --set geometry.spacing="$sp" --set time.t_end=1e-9 "${quiet_out[@]}"
    cnt=$(json "$work/count-l.json" particles)
    [[ $n == "$l_n" ]] && same_dx=$cnt
    d=$(( cnt > l_total ? cnt - l_total : l_total - cnt ))
    if [[ -z $best_d || $d -lt $best_d ]]; then best_d=$d; best_n=$n; cp "$work/count-l.json" "$work/count-l-best.json"; fi
    (( cnt > l_total )) && break
  done
  l_sp=$(calc "$l_L / $best_n")
  n_l=$(json "$work/count-l-best.json" particles)
  c_ours_l=$(json "$work/count-l-best.json" sound_speed)
  h_l=$(calc "$l_hdx * $l_sp")
  dt_l=$(ours_dt "$l_dt" "$h_l" "$l_nu" "$c_ours_l")
  geo_rows+=("| lattice_cylinders | $(json "$pl" particles.fluid) + $(json "$pl" particles.solid) = $l_total ($l_n x $l_n sites, whole cylinder solid) | $same_dx at $l_n per side; **$(json "$work/count-l-best.json" fluid_particles) + $((n_l - $(json "$work/count-l-best.json" fluid_particles))) = $n_l** at $best_n per side (boundary = cylinder annulus of the kernel support) |")

  # ---------------------------------------------------------------- timed runs
  echo "vs_pysph.sh: throughput runs ($steps_p Poiseuille steps, $steps_l lattice steps; threads $threads_list)" >&2
  for case in poiseuille lattice_cylinders; do
    if [[ $case == poiseuille ]]; then
      steps=$steps_p; ours_case=("${pois_args[@]}" --set geometry.particles_along="$along" "${tp_scheme[@]}"); dt=$dt_p
    else
      steps=$steps_l; ours_case=("${lat_args[@]}" --set geometry.spacing="$l_sp" "${tp_scheme[@]}"); dt=$dt_l
    fi
    t_end=$(calc "repr(($steps - 0.5) * $dt)")  # N steps: see ours_dt
    for th in $threads_list; do
      d="$work/tp-$case-pysph-$th"
      ps_wall=""; o_wall=""
      for ((rep = 1; rep <= repeat; rep++)); do  # alternate the codes, keep each one's fastest
        pysph "$case" "$th" "$d" --max-steps "$steps" --disable-output -q
        py pysph-run "$d" >"$d.json"
        ps_steps=$(json "$d.json" steps); w=$(json "$d.json" run_s)
        [[ $ps_steps == "$steps" ]] || die "PySPH $case took $ps_steps steps, asked $steps (its tf ends the run first: use fewer steps)"
        ps_wall=$(calc "min(${ps_wall:-math.inf}, $w)")
        s="$work/tp-$case-ours-$th.json"
        ours "$work/tp-$case-ours-$th.log" "$s" "$th" "${ours_case[@]}" \
          --set time.dt="$dt" --set time.t_end="$t_end" "${quiet_out[@]}"
        o_steps=$(json "$s" steps); w=$(json "$s" wall_s); o_n=$(json "$s" particles)
        [[ $o_steps == "$steps" ]] || die "our $case run took $o_steps steps, asked $steps"
        o_wall=$(calc "min(${o_wall:-math.inf}, $w)")
      done
      ps_n=$(json "${P[$case]}" total)
      o_rate=$(calc "$o_n * $o_steps / $o_wall"); ps_rate=$(calc "$ps_n * $ps_steps / $ps_wall")
      tp_rows+=("| $case | $o_n / $ps_n | $steps | $th ($( [[ $th -gt 1 ]] && echo "--openmp" || echo "serial")) | $(fmt "$o_wall" .3g) / $(fmt "$ps_wall" .3g) | $(fmt "$o_rate" .3g) / $(fmt "$ps_rate" .3g) | **$(fmt "$(calc "$o_rate / $ps_rate")" .2f)** |")
      echo "vs_pysph.sh:   $case threads $th: ours $(fmt "$o_rate" .3g)/s, PySPH $(fmt "$ps_rate" .3g)/s" >&2
    done
  done
fi

# ------------------------------------------------------------------ time to solution
tts_rows=()
if [[ $do_tts == 1 ]]; then
  echo "vs_pysph.sh: time-to-solution runs (t_end $tts_t_end s, one thread each)" >&2
  bins=$p_rows
  errs=(--width "$p_W" --nu "$p_nu" --force "$p_F" --bins "$bins")
  # PySPH: its example at its own resolution (60 rows across), dumps every N steps.
  d="$work/tts-pysph"
  pysph poiseuille 1 "$d" --tf "$tts_t_end" --pfreq "$tts_every" -q
  py pysph-run "$d" >"$d.json"
  py pysph-errors "$d" "${errs[@]}" --python-lib "$bin_dir/../lib/python" --csv "$d.csv" >"$d.errjson"
  py first-below "$d.csv" --threshold "$threshold" >"$d.first.json"

  # Ours: SPH_STATE recorded by lcm-logger; a snapshot's utime is its publish
  # wall clock, the step-0 snapshot is published as stepping starts.
  isolate=0
  if [[ $(id -u) == 0 ]] && command -v unshare >/dev/null && command -v ip >/dev/null &&
     unshare -n true 2>/dev/null; then isolate=1; fi
  if [[ $isolate == 1 ]]; then
    url='udpm://239.255.76.67:7667?ttl=0&recv_buf_size=8388608'
  else
    url="udpm://239.255.76.67:$((7700 + RANDOM % 200))?ttl=0&recv_buf_size=8388608"
    echo "vs_pysph.sh: warning: no private network namespace (needs root + unshare); recording on the host bus $url" >&2
  fi
  # record_ours NAME STATE_EVERY args...
  record_ours() {
    local name=$1 every=$2; shift 2
    local log="$work/$name.lcmlog" summ="$work/$name.json" out="$work/$name.log"
    rm -f "$log" "$summ"
    local inner='
      set -u
      if [ "$1" = 1 ]; then
        ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo || exit 97
      fi
      lcm-logger -q -f -c SPH_STATE --lcm-url="$2" "$3" & lp=$!  # 1.3.1: no short -l
      sleep 1
      kill -0 $lp 2>/dev/null || { echo "lcm-logger did not start"; exit 98; }
      shift 3
      rc=0; "$@" || rc=$?
      sleep 1; kill -INT $lp; wait $lp
      exit $rc'
    local wrap=(bash -c "$inner" inner "$isolate" "$url" "$log")
    [[ $isolate == 1 ]] && wrap=(unshare -n "${wrap[@]}")
    OMP_NUM_THREADS=1 run_logged "$out" "${wrap[@]}" "$solver" --lcm-url "$url" --no-progress \
      --summary-json "$summ" "$@" --set output.state_every="$every" \
      --set output.diagnostics_every=1000000000 --set output.progress_period=1000000
    [[ $(json "$summ" status) == ok ]] || die "solver_node run $name not ok"
    py ours-errors "$log" --python-lib "$bin_dir/../lib/python" "${errs[@]}" --csv "$work/$name.csv" >"$work/$name.errjson"
    py first-below "$work/$name.csv" --threshold "$threshold" >"$work/$name.first.json"
  }
  # (a) PySPH's numerics where we have them: its kernel, h/dx, dt, rows and columns,
  #     one force evaluation a step (leapfrog, as pois_args sets).
  #     Same number of steps as PySPH's --tf run.
  h_t=$(calc "$p_hdx * $p_W / $p_rows")
  dt_a=$(ours_dt "$p_dt" "$h_t" "$p_nu" 0)
  t_end_a=$(calc "repr((round($tts_t_end / $p_dt) - 0.5) * $dt_a)")
  record_ours tts-ours "$tts_every" "${pois_args[@]}" --set geometry.particles_along="$p_cols" \
    --set time.dt="$dt_a" --set time.t_end="$t_end_a"
  # (b) our shipped numerics (config/poiseuille.yaml: h = 1.5 dx, adaptive dt,
  #     midpoint) on the same physical problem and the same particle rows and
  #     columns; (c) the same with the leapfrog (one evaluation a step);
  #     (d), (e): (b), (c) with the implicit viscous step (time.viscous:
  #     implicit, docs/physics.md sec. 22), whose dt is the acoustic limit,
  #     snapshots every step (about 0.2 s of simulated time here).
  h_def=$(calc "1.5 * $p_W / $p_rows")
  every_def=$(calc "max(1, round($tts_every * $p_dt / (0.125 * $h_def**2 / $p_nu)))")
  #     (f): (e) with PySPH's own sound speed c0 (Morris's rule gives 25 times
  #     more here, set by the body-force term, docs/physics.md sec. 10): dt =
  #     0.25 h / c0, half the slowest mode's decay time, which backward Euler
  #     damps stably; run to twice PySPH's t_end, as its answer comes later
  #     in simulated time (the transient is damped by 1 / (1 + dt / tau) a step).
  tts_ours=(tts-ours-default tts-ours-default-leapfrog tts-ours-implicit tts-ours-implicit-leapfrog
            tts-ours-implicit-leapfrog-c0)
  for name in "${tts_ours[@]}"; do
    integ=midpoint; [[ $name == *leapfrog* ]] && integ=leapfrog
    viscous=explicit; every=$every_def; extra=(--set time.t_end="$tts_t_end")
    [[ $name == tts-ours-implicit* ]] && { viscous=implicit; every=1; }
    [[ $name == *-c0 ]] && extra=(--set sph.sound_speed="$p_c0" --set time.t_end="$(calc "2 * $tts_t_end")")
    record_ours "$name" "$every" --config "$repo/config/poiseuille.yaml" \
      --set geometry.width="$p_W" --set geometry.particles_across="$p_rows" --set geometry.particles_along="$p_cols" \
      --set fluid.nu="$p_nu" --set fluid.rho0="$p_rho" --set forcing.body_force="$p_F" \
      --set time.integrator="$integ" --set time.viscous="$viscous" "${extra[@]}"
  done

  tts_row() {  # LABEL NUMERICS PARTICLES C DT FIRSTJSON STEPS_TOTAL WALL_TOTAL CORRECTED?
    local f=$6 dt
    if [[ $5 == mean* ]]; then dt="mean $(fmt "${5#mean }" .4g)"; else dt=$(fmt "$5" .4g); fi
    set -- "$1" "$2" "$3" "$4" "$dt" "${@:6}"
    if [[ $(json "$f" reached) == True ]]; then
      local wc="$(fmt "$(json "$f" wall_corrected)" .3g)"
      [[ $9 == 1 ]] || wc="="
      local again="no"
      [[ $(json "$f" above_again_t) == None ]] || again="yes, at t = $(fmt "$(json "$f" above_again_t)" .4g) s"
      # PySPH's wall time to the threshold over this run's (its raw one, dump cost included)
      local sooner="-"
      [[ -n $pysph_tts_wall ]] && sooner="$(fmt "$(calc "$pysph_tts_wall / max($(json "$f" wall), 1e-9)")" .3g)"
      tts_rows+=("| $1 | $2 | $3 | $(fmt "$4" .3g) | $5 | $(json "$f" step) | $(fmt "$(json "$f" t)" .4g) | **$(fmt "$(json "$f" wall)" .3g)** | $wc | **$sooner** | $(fmt "$(json "$f" l2)" .3e) | $again | $(fmt "$(json "$f" min_l2)" .3e) / $(fmt "$(json "$f" final_l2)" .3e) | $7 in $(fmt "$8" .3g) s |")
    else
      tts_rows+=("| $1 | $2 | $3 | $(fmt "$4" .3g) | $5 | not reached by t = $(fmt "$(json "$f" final_t)" .4g) s | | | | | | | $(fmt "$(json "$f" min_l2)" .3e) / $(fmt "$(json "$f" final_l2)" .3e) | $7 in $(fmt "$8" .3g) s |")
    fi
  }
  pysph_tts_wall=""  # PySPH's wall s to the threshold, if it got there
  [[ $(json "$d.first.json" reached) == True ]] && pysph_tts_wall=$(json "$d.first.json" wall)
  tts_row "PySPH $pysph_version poiseuille" "TVF, $p_kernel, h = $p_hdx dx, PEC (1 force evaluation/step)" \
    "$(json "$pp" total)" "$p_c0" "$p_dt" "$d.first.json" "$(json "$d.json" steps)" "$(json "$d.json" run_s)" 1
  s="$work/tts-ours.json"
  tts_row "(a) ours, PySPH's numerics" "$(json "$s" formulation), $(json "$s" kernel), h = $(json "$s" h_over_dx) dx, $(json "$s" integrator), fixed dt, $(json "$s" wall) walls" \
    "$(json "$s" particles)" "$(json "$s" sound_speed)" "$dt_a" \
    "$work/tts-ours.first.json" "$(json "$s" steps)" "$(json "$s" wall_s)" 0
  for name in "${tts_ours[@]}"; do
    s="$work/$name.json"
    case $name in
      tts-ours-default) label="(b) ours, shipped numerics"; visc="explicit viscosity" ;;
      tts-ours-default-leapfrog) label="(c) ours, shipped numerics + leapfrog"; visc="explicit viscosity" ;;
      tts-ours-implicit) label="(d) ours, shipped numerics + implicit viscosity"; visc="implicit viscosity" ;;
      tts-ours-implicit-leapfrog) label="(e) ours, shipped numerics + implicit viscosity + leapfrog"; visc="implicit viscosity" ;;
      tts-ours-implicit-leapfrog-c0) label="(f) (e) with PySPH's c0"; visc="implicit viscosity" ;;
    esac
    tts_row "$label" "$(json "$s" formulation), $(json "$s" kernel), h = $(json "$s" h_over_dx) dx, $(json "$s" integrator), $visc, adaptive dt, $(json "$s" wall) walls" \
      "$(json "$s" particles)" "$(json "$s" sound_speed)" "mean $(calc "$(json "$s" t) / $(json "$s" steps)")" \
      "$work/$name.first.json" "$(json "$s" steps)" "$(json "$s" wall_s)" 0
  done
fi

# ------------------------------------------------------------------ report
echo "# sphlcm vs PySPH $pysph_version ($(nproc) cores, $(date -u +%Y-%m-%dT%H:%MZ), $busy_start cores busy just before the runs)"
echo
if [[ $(calc "int($busy_start > 0.2)") == 1 ]]; then
  echo "**Warning: the machine was busy ($busy_start cores busy before the runs started): the timings,"
  echo "above all the multi-thread ones (OpenMP threads wait on a core another job holds), are not reliable.**"
  echo
fi
echo "Our solver: \`$solver\`. PySPH: Debian python3-pysph, its shipped examples run unmodified"
echo "(\`$python -m pysph.examples.NAME\`), each timed on its second run (the first compiles its Cython)."
echo
echo "## PySPH's example parameters (read from each run's first dump and log)"
echo
echo "| example | particles (fluid + wall/solid) | dx | h / dx | kernel | dt | c0 = sqrt(p0/rho0) | nu | body force | rho0 | geometry | scheme |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for ex in poiseuille lattice_cylinders; do
  f=${P[$ex]:-}; [[ -n $f ]] || continue
  if [[ $ex == poiseuille ]]; then geo="channel width $(fmt "$(json "$f" width)" .4g), length $(fmt "$(json "$f" length)" .4g) (periodic x)"
  else geo="cell $(fmt "$(json "$f" cell)" .4g) (periodic x, y), cylinder radius $(fmt "$(json "$f" radius)" .4g)"; fi
  echo "| $ex | $(json "$f" fluid) + $(( $(json "$f" total) - $(json "$f" fluid) )) = $(json "$f" total) | $(fmt "$(json "$f" dx)" .4g) | $(fmt "$(json "$f" h_over_dx)" .4g) | $(json "$f" kernel) | $(fmt "$(json "$f" dt)" .4g) | $(fmt "$(json "$f" c0)" .4g) | $(fmt "$(json "$f" nu)" .4g) | $(fmt "$(json "$f" body_force)" .4g) | $(fmt "$(json "$f" rho0)" .4g) | $geo | TVF, $(json "$f" integrator), $(json "$f" nnps), background pressure $(fmt "$(json "$f" pb)" .4g) |"
done
echo

if [[ $do_tp == 1 ]]; then
  echo "## Particle counts"
  echo
  echo "| case | PySPH | ours (bold: the run used) |"
  echo "|---|---|---|"
  printf '%s\n' "${geo_rows[@]}"
  echo
  echo "## Throughput"
  echo
  echo "particle-updates/s = particles (fluid + wall/solid) x steps / wall time of the stepping loop."
  echo "PySPH: its \"Run took\" time (\`cpu_time\` of its .info file, a wall-clock interval around"
  echo "\`solver.solve()\`: the step loop plus one initial force evaluation; --disable-output, -q),"
  echo "steps counted from its profile_info.csv; particles = real particles of its first dump (no"
  echo "periodic ghosts). Ours: \`wall_s\` of the summary JSON (from the start of \`SolverNode::run()\`,"
  echo "after the case is built, to the end of the loop), --lcm-url memq://, no snapshots or"
  echo "diagnostics published between the first and last step. Same kernel, h/dx and number of"
  echo "steps; our dt = min(PySPH's, our stability limit) x (1 - 1e-9), t_end = (steps - 1/2) dt (the"
  echo "last step is a half step). Per step PySPH's PEC integrator evaluates forces once, and so does"
  echo "our time.integrator=leapfrog (drift-kick-drift). Fastest of $repeat run(s) each. ratio = ours / PySPH."
  echo "Both cases with PySPH's scheme where we have it: transport velocity (TVF), relative EOS, Adami walls,"
  echo "summation density, no gradient correction (${tp_scheme[*]})."
  echo "Poiseuille: PySPH's physical parameters; lattice: PySPH's nu, F, rho0, cell and radius, our"
  echo "case file's c = $(fmt "${c_ours_l:-0}" .3g) m/s (PySPH's c0 = $(fmt "$(json "${P[lattice_cylinders]}" c0)" .3g))."
  echo "OMP_NUM_THREADS = threads for both; PySPH's serial build at 1 thread, its --openmp build above."
  echo
  echo "| case | particles (ours / PySPH) | steps | threads | wall s (ours / PySPH) | particle-updates/s (ours / PySPH) | ratio ours / PySPH |"
  echo "|---|---|---|---|---|---|---|"
  printf '%s\n' "${tp_rows[@]}"
  echo
fi

if [[ $do_tts == 1 ]]; then
  echo "## Time to solution: plane Poiseuille flow, $p_rows particles across"
  echo
  echo "Physical problem (PySPH's example): channel width L = $p_W, nu = $p_nu, body force F = $p_F,"
  echo "rho0 = $p_rho, fluid at rest at t = 0; steady solution u(y) = F y (L - y) / (2 nu), peak"
  echo "$(fmt "$(calc "$p_F * $p_W**2 / (8 * $p_nu)")" .4g); slowest transient mode decays with L^2 / (pi^2 nu) = $(fmt "$(calc "$p_W**2 / (math.pi**2 * $p_nu)")" .4g) s."
  echo "Error as our sph/profile.cpp profile_errors() defines l2_rel, but against the exact STEADY profile:"
  echo "fluid particles binned by y into $bins bins over [0, L] (one per fluid row), u averaged per bin,"
  echo "exact u at the bin's mean y, L2 = sqrt(sum (u - u_exact)^2 / sum u_exact^2)."
  echo "wall s = wall clock from the start of stepping to the first sample with L2 < $threshold: PySPH, mtime of"
  echo "that dump minus the step-0 dump's (dumps every $tts_every steps, .hdf5); ours, the publish utime"
  echo "of that SPH_STATE snapshot minus the step-0 snapshot's (recorded with lcm-logger; snapshots every"
  echo "$tts_every steps for (a), $every_def for (b) and (c), i.e. every $(fmt "$(calc "$tts_every * $p_dt")" .3g) s of simulated time;"
  echo "every step for (d), (e) and (f), whose dt is the acoustic limit 0.25 h / c)."
  echo "\"dump cost removed\" subtracts PySPH's mean Solver.dump_output time per dump written so far"
  echo "(ours keeps its publishing in its wall time: a few % of a step at this size and interval, see sph_bench). One thread each (OMP_NUM_THREADS=1, PySPH serial)."
  echo "c: PySPH's example sets c0 = 10 Vmax; ours is Morris's rule (sph.sound_speed absent), but for (f): PySPH's c0,"
  echo "run to t = $(fmt "$(calc "2 * $tts_t_end")" .4g) s."
  echo
  echo "sooner = PySPH's wall s over the run's wall s (both to the first sample below $threshold; PySPH's with its dump cost)."
  echo
  echo "| run | numerics | particles | c | dt | steps to L2 < $threshold | t s | wall s | wall s, dump cost removed | sooner than PySPH | L2 there | back above $threshold later? | L2 min / at t_end | whole run: steps in wall s |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  printf '%s\n' "${tts_rows[@]}"
  echo
fi
echo "Total time of this script: $(( $(date +%s) - start_all )) s."
