#!/usr/bin/env bash
# Fills docs/figures/ (PNG only, to keep the repository small; the SVGs stay
# in the sweep folders) from the shipped sweeps' output in runs/sweeps/ and
# the case runs in runs/cases/ (tools/plot/case_runs.sh). Run those first
# (docs/results.md gives each command). One that has not been run is skipped
# with a note and its old figure kept.
#   tools/plot/docs_figures.sh [BUILD_DIR]   (default build)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build}/bin; sweeps=runs/sweeps; fig=docs/figures
mkdir -p "$fig"  # overwrites its own figures; keeps the others (dashboard.png is README.md's)

# sweep_figures SWEEP PREFIX FIGURE...: sph_plot the sweep, copy FIGURE.png as PREFIX_FIGURE.png.
sweep_figures() {
  local sweep=$1 prefix=$2; shift 2
  if [ ! -f "$sweeps/$sweep/results.csv" ]; then echo "skipped $sweep: not run"; return; fi
  "$bin/sph_plot" "$sweeps/$sweep" > /dev/null
  for f in "$@"; do cp "$sweeps/$sweep/plots/$f.png" "$fig/${prefix}_$f.png"; done
}
# run_figure SWEEP POINT FIGURE NAME: sph_plot one point's run folder, copy FIGURE.png as NAME.png.
run_figure() {
  local run=$sweeps/$1/runs/$2
  if [ ! -f "$run/solver_summary.json" ]; then echo "skipped $1/$2: not run"; return; fi
  "$bin/sph_plot" "$run" > /dev/null
  cp "$run/plots/$3.png" "$fig/$4.png"
}

sweep_figures poiseuille_sound_speed poiseuille l2_rel_vs_c linf_rel_vs_c
sweep_figures poiseuille_smoothing_length poiseuille l2_rel_vs_h_over_dx
sweep_figures couette_sound_speed couette l2_rel_vs_c
sweep_figures poiseuille_gradient_correction poiseuille_gradient_correction l2_rel_vs_c
sweep_figures cylinder_lattice_sound_speed lattice superficial_velocity_vs_c
sweep_figures cylinder_lattice_smoothing_length lattice superficial_velocity_vs_h_over_dx
sweep_figures taylor_green_sound_speed taylor_green decay_rate_error_vs_c l1_velocity_vs_c
sweep_figures taylor_green_smoothing_length taylor_green decay_rate_error_vs_h_over_dx
sweep_figures cavity_sound_speed cavity ghia_u_max_error_vs_c ghia_v_max_error_vs_c
p=particles_across_50-density_summation-pressure_gradient_
run_figure poiseuille_sound_speed ${p}asymmetric-sound_speed_factor_1 final_profile poiseuille_50_asymmetric_c1_final_profile
run_figure poiseuille_sound_speed ${p}symmetric-sound_speed_factor_16 errors_vs_time poiseuille_50_symmetric_c16_errors_vs_time
run_figure cylinder_lattice_sound_speed pressure_gradient_asymmetric-sound_speed_0.01 speed_field lattice_asymmetric_c0.01_speed_field
# The long lattice runs of docs/validation.md ("Cylinder lattice (Re = 0.03)", issue 11).
lr=runs/lattice_long
if [ -f $lr/old/run.lcmlog ] && [ -f $lr/c3_absolute/run.lcmlog ] && [ -f $lr/new/run.lcmlog ]; then
  "$bin/lattice_long_run" $lr/plots old=$lr/old c3_absolute=$lr/c3_absolute new=$lr/new > /dev/null
  for f in flux field_old field_c3_absolute field_new; do cp "$lr/plots/lattice_long_run_$f.png" "$fig/"; done
else
  echo "skipped $lr: not run"
fi
# The 1e-3 m run of the same section.
if [ -f $lr/fine/run.lcmlog ]; then
  "$bin/lattice_long_run" $lr/plots_fine fine=$lr/fine > /dev/null
  cp $lr/plots_fine/lattice_long_run_flux.png "$fig/lattice_long_run_fine_flux.png"
  cp $lr/plots_fine/lattice_long_run_field_fine.png "$fig/"
else
  echo "skipped $lr/fine: not run"
fi

# case_figures NAME FIGURE...: sph_plot runs/cases/NAME, copy FIGURE.png as NAME_FIGURE.png.
case_figures() {
  local name=$1 run=runs/cases/$1; shift
  if [ ! -f "$run/solver_summary.json" ]; then echo "skipped case $name: not run"; return; fi
  "$bin/sph_plot" "$run" > /dev/null
  for f in "$@"; do cp "$run/plots/$f.png" "$fig/${name}_$f.png"; done
}
case_figures taylor_green speed_field measures_vs_time final_profile
case_figures cavity speed_field final_profile measures_vs_time
case_figures cavity_stokes speed_field final_profile
case_figures custom_channel_cylinder speed_field measures_vs_time
case_figures custom_random_cylinders speed_field
ls -l "$fig"
