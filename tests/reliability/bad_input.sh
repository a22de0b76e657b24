#!/usr/bin/env bash
# Bad input, table-driven: config files, --set options, checkpoint options and
# launch files. Every case must exit 2 with ONE message line that names the
# source (file or --set option), the key's dotted path and what was expected,
# and must create nothing on disk (summary, checkpoint dir, run dir, cwd).
# Usage: bad_input.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cfgdir=$tmp/cfg; out=$tmp/out; work=$tmp/cwd
mkdir -p "$cfgdir" "$out" "$work"
pass=0; fail=0
poi=$src/config/poiseuille.yaml
cyl=$src/config/cylinder_lattice.yaml

# file NAME TEXT: writes a config/launch file into $cfgdir
file() { printf '%s' "$2" > "$cfgdir/$1"; }

# check NAME FRAGMENTS -- COMMAND...: FRAGMENTS is a |-separated list of texts
# the single message line must all contain.
check() {
  local name=$1 frags=$2; shift 3
  local text rc lines ok=1 why=""
  text=$(cd "$work" && "$@" 2>&1); rc=$?
  lines=$(grep -c . <<<"$text")
  [ "$rc" = 2 ] || { ok=0; why+=" exit $rc (want 2);"; }
  [ "$lines" = 1 ] || { ok=0; why+=" $lines lines (want 1);"; }
  IFS='|' read -ra parts <<<"$frags"
  for f in "${parts[@]}"; do grep -qF -- "$f" <<<"$text" || { ok=0; why+=" no '$f';"; }; done
  if [ -n "$(ls -A "$out")" ] || [ -n "$(ls -A "$work")" ]; then
    ok=0; why+=" created: $(cd "$tmp" && find out cwd -mindepth 1 | tr '\n' ' ');"
    rm -rf "${out:?}"/* "${work:?}"/*
  fi
  if [ $ok = 1 ]; then pass=$((pass + 1)); echo "ok   $name: $text"
  else fail=$((fail + 1)); echo "FAIL $name:$why output: $text"; fi
}

solver() { "$bin/solver_node" --lcm-url memq:// --no-progress --summary-json "$out/summary.json" \
             --profile-csv "$out/profile.csv" "$@"; }
solver_ck() { solver --checkpoint-dir "$out/ckpt" "$@"; }

# --- config files ----------------------------------------------------------
file unknown_top.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\nbogus: 1\n'
check unknown_top_key "unknown_top.yaml|bogus|unknown key" -- solver_ck --config "$cfgdir/unknown_top.yaml"
file unknown_nested.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\nsph: {pressure_gradeint: symmetric}\n'
check unknown_nested_key "unknown_nested.yaml|sph.pressure_gradeint|unknown key" -- solver_ck --config "$cfgdir/unknown_nested.yaml"
file type_h.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\nsph: {h_over_dx: abc}\n'
check wrong_type_number "type_h.yaml|sph.h_over_dx|expected" -- solver_ck --config "$cfgdir/type_h.yaml"
file type_int.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ngeometry: {particles_across: 4.5}\n'
check wrong_type_integer "type_int.yaml|geometry.particles_across|expected" -- solver_ck --config "$cfgdir/type_int.yaml"
file type_list.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ntime: {t_end: [1, 2]}\n'
check wrong_type_list "type_list.yaml|time.t_end|expected" -- solver_ck --config "$cfgdir/type_list.yaml"
file type_section.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\nsph: 3\n'
check section_not_a_map "type_section.yaml|sph|expected" -- solver_ck --config "$cfgdir/type_section.yaml"
file c_zero.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\nsph: {sound_speed: 0}\n'
check sound_speed_zero "c_zero.yaml|sph.sound_speed|> 0" -- solver_ck --config "$cfgdir/c_zero.yaml"
file h_zero.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\nsph: {h_over_dx: 0}\n'
check h_over_dx_zero "h_zero.yaml|sph.h_over_dx|expected" -- solver_ck --config "$cfgdir/h_zero.yaml"
file n3.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ngeometry: {particles_across: 3}\n'
check particles_across_3 "n3.yaml|geometry.particles_across|>= 4" -- solver_ck --config "$cfgdir/n3.yaml"
file tend0.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ntime: {t_end: 0}\n'
check t_end_zero "tend0.yaml|time.t_end|> 0" -- solver_ck --config "$cfgdir/tend0.yaml"
file nocase.yaml $'forcing: {body_force: 1e-4}\n'
check case_missing "nocase.yaml|case|missing" -- solver_ck --config "$cfgdir/nocase.yaml"
file badcase.yaml $'case: channel\nforcing: {body_force: 1e-4}\n'
check case_unknown "badcase.yaml|case|poiseuille" -- solver_ck --config "$cfgdir/badcase.yaml"
file couette0.yaml $'case: couette\n'
check couette_without_wall_velocity "couette0.yaml|forcing.wall_velocity|non-zero" -- solver_ck --config "$cfgdir/couette0.yaml"
file malformed.yaml $'case: poiseuille\nsph: [1,\n'
check malformed_yaml "malformed.yaml|malformed YAML|line" -- solver_ck --config "$cfgdir/malformed.yaml"
file empty.yaml ''
check empty_file "empty.yaml|empty" -- solver_ck --config "$cfgdir/empty.yaml"
file list.yaml $'- case\n- poiseuille\n'
check top_level_list "list.yaml|expected a YAML map" -- solver_ck --config "$cfgdir/list.yaml"
check missing_file "/no/such/case.yaml|cannot open" -- solver_ck --config /no/such/case.yaml
check directory_as_config "$cfgdir|not a regular file" -- solver_ck --config "$cfgdir"
file fixed_dt.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ntime: {dt: 0.5}\n'
file viscous_type.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ntime: {viscous: implicit, viscous_max_iterations: many}\n'
check file_viscous_iterations_type "viscous_type.yaml|time.viscous_max_iterations|expected" -- solver_ck --config "$cfgdir/viscous_type.yaml"
check file_dt_above_limit "fixed_dt.yaml|time.dt|stability limit" -- solver_ck --config "$cfgdir/fixed_dt.yaml"
file cyl_radius.yaml $'case: cylinder_lattice\nforcing: {body_force: 1e-7}\ngeometry: {cell: 0.1, radius: 0.05}\n'
check file_cylinder_does_not_fit "cyl_radius.yaml|geometry.radius|does not fit" -- solver_ck --config "$cfgdir/cyl_radius.yaml"

# --- --set overrides -------------------------------------------------------
check set_unknown_key "--set sph.nope|unknown key" -- solver_ck --config "$poi" --set sph.nope=1
check set_negative_c "--set sph.sound_speed|expected a value > 0" -- solver_ck --config "$poi" --set sph.sound_speed=-1
check set_h_negative "--set sph.h_over_dx|expected" -- solver_ck --config "$poi" --set sph.h_over_dx=-1
check set_t_end_negative "--set time.t_end|> 0" -- solver_ck --config "$poi" --set time.t_end=-1
check set_enum "--set sph.kernel|quintic" -- solver_ck --config "$poi" --set sph.kernel=gaussian
check set_no_equals "--set sph.kernel|expected key=value" -- solver_ck --config "$poi" --set sph.kernel
check set_not_a_section "--set case.foo|not a section" -- solver_ck --config "$poi" --set case.foo=1
check set_malformed_value "--set sph.h_over_dx|malformed YAML" -- solver_ck --config "$poi" --set 'sph.h_over_dx=[1,'
check set_nu_zero "--set fluid.nu|> 0" -- solver_ck --config "$poi" --set fluid.nu=0
check set_chunk_too_big "--set output.chunk_particles|4000" -- solver_ck --config "$poi" --set output.chunk_particles=5000
check set_max_density_negative "--set limits.max_density_variation|> 0" -- solver_ck --config "$poi" --set limits.max_density_variation=-1
check set_checkpoint_every_negative "--set output.checkpoint_every|>= 0" -- solver_ck --config "$poi" --set output.checkpoint_every=-1
check set_dt_above_limit "--set time.dt|stability limit" -- solver_ck --config "$poi" --set time.dt=1
check set_viscous_enum "--set time.viscous|implicit" -- solver_ck --config "$poi" --set time.viscous=implicitly
check set_viscous_tolerance_zero "--set time.viscous_tolerance|1e-15" -- solver_ck --config "$poi" --set sph.wall=adami --set time.viscous=implicit --set time.viscous_tolerance=0
check set_viscous_tolerance_one "--set time.viscous_tolerance|0.1" -- solver_ck --config "$poi" --set sph.wall=adami --set time.viscous=implicit --set time.viscous_tolerance=1
check set_viscous_iterations_zero "--set time.viscous_max_iterations|>= 1" -- solver_ck --config "$poi" --set time.viscous_max_iterations=0
check set_implicit_dt_above_limit "--set time.dt|stability limit|time.viscous: implicit" -- solver_ck --config "$poi" --set sph.wall=adami --set time.viscous=implicit --set time.dt=1
check cylinder_does_not_fit "--set geometry.radius|does not fit" -- solver_ck --config "$cyl" --set geometry.radius=0.06
check cylinder_spacing_not_whole "--set geometry.spacing|whole fraction" -- solver_ck --config "$cyl" --set geometry.spacing=0.003

# --- solver options --------------------------------------------------------
check no_config "--config FILE is required" -- solver
check resume_and_config "--resume DIR takes the config from the checkpoint" -- solver --config "$poi" --resume "$tmp"
check resume_no_checkpoint "--resume|$cfgdir/checkpoint.bin|no checkpoint" -- solver --resume "$cfgdir"
printf 'x' > "$tmp/plainfile"
check checkpoint_dir_under_file "--checkpoint-dir $tmp/plainfile/ck|cannot create" -- solver --config "$poi" --checkpoint-dir "$tmp/plainfile/ck"
check checkpoint_dir_is_file "--checkpoint-dir $tmp/plainfile|not a folder" -- solver --config "$poi" --checkpoint-dir "$tmp/plainfile"


# --- issue 16: strict YAML, bounds, echoes ---------------------------------
file dup_top.yaml $'case: poiseuille\ncase: couette\nforcing: {body_force: 1e-4}\n'
check duplicate_top_key "dup_top.yaml|'case' given twice" -- solver_ck --config "$cfgdir/dup_top.yaml"
file dup_nested.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\nsph: {kernel: quintic, kernel: wendland_c2}\n'
check duplicate_nested_key "dup_nested.yaml|'sph.kernel' given twice" -- solver_ck --config "$cfgdir/dup_nested.yaml"
file alias.yaml $'case: poiseuille\nforcing: &f {body_force: 1e-4}\nlimits: *f\n'
check alias_refused "alias.yaml|aliases" -- solver_ck --config "$cfgdir/alias.yaml"
file twodocs.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\n---\ncase: couette\n'
check two_documents "twodocs.yaml|more than one YAML document" -- solver_ck --config "$cfgdir/twodocs.yaml"
file hex.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ngeometry: {particles_across: 0x10}\n'
check hex_integer "hex.yaml|geometry.particles_across|expected an integer" -- solver_ck --config "$cfgdir/hex.yaml"
file octal.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\noutput: {state_every: 1_000}\n'
check underscore_integer "octal.yaml|output.state_every|expected an integer" -- solver_ck --config "$cfgdir/octal.yaml"
for key in sph.sound_speed forcing.body_force fluid.rho0 time.t_end fluid.nu; do
  forcing='forcing: {body_force: 1e-4}'; [ "$key" = forcing.body_force ] && forcing=''
  file "inf_$key.yaml" "case: poiseuille
$forcing
${key%%.*}: {${key#*.}: .inf}
"
  check "infinite_$key" "inf_$key.yaml|$key|expected a finite number" -- solver_ck --config "$cfgdir/inf_$key.yaml"
done
file nan.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\nsph: {h_over_dx: .nan}\n'
check nan_value "nan.yaml|sph.h_over_dx|expected a finite number" -- solver_ck --config "$cfgdir/nan.yaml"
file overflow.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\nfluid: {nu: 1e999}\n'
check overflowing_number "overflow.yaml|fluid.nu|finite" -- solver_ck --config "$cfgdir/overflow.yaml"
file tiny_dt.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ntime: {dt: 1e-300}\n'
check dt_forever "tiny_dt.yaml|time.dt|steps" -- solver_ck --config "$cfgdir/tiny_dt.yaml"
file long_run.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ntime: {t_end: 1e300}\n'
check t_end_forever "long_run.yaml|time.t_end|steps" -- solver_ck --config "$cfgdir/long_run.yaml"
file n_overflow.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ngeometry: {particles_across: 536870912}\n'
check particles_overflow_int "n_overflow.yaml|geometry.particles_across|particles; this host takes at most" -- solver_ck --config "$cfgdir/n_overflow.yaml"
file n_million.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ngeometry: {particles_across: 1000000}\n'
check particles_past_memory "n_million.yaml|geometry.particles_across|particles" -- solver_ck --config "$cfgdir/n_million.yaml"
file along.yaml $'case: poiseuille\nforcing: {body_force: 1e-4}\ngeometry: {particles_along: 2000000000}\n'
check particles_along_past_memory "along.yaml|geometry.particles_along|particles" -- solver_ck --config "$cfgdir/along.yaml"
file lattice_fine.yaml $'case: cylinder_lattice\nforcing: {body_force: 1e-7}\ngeometry: {cell: 0.1, radius: 0.02, spacing: 1e-6}\n'
check lattice_spacing_past_memory "lattice_fine.yaml|geometry.spacing|particles" -- solver_ck --config "$cfgdir/lattice_fine.yaml"
python3 -c "
import sys
with open(sys.argv[1], 'w') as f:
    f.write('case: poiseuille\n')
    for i in range(120000): f.write(f'unknown_key_{i}: {i}\n')" "$cfgdir/huge.yaml"
check huge_file "huge.yaml|bytes, more than the limit" -- solver_ck --config "$cfgdir/huge.yaml"
long=$(printf 'x%.0s' $(seq 5000))
file long_value.yaml "case: poiseuille
forcing: {body_force: 1e-4}
sph: {kernel: $long}
"
check long_value_clipped "long_value.yaml|sph.kernel|(5000 characters)" -- solver_ck --config "$cfgdir/long_value.yaml"
check set_whole_section_empty "--set sph|expected a value after '='" -- solver_ck --config "$poi" --set sph=
check set_time_section_empty "--set time|expected a value after '='" -- solver_ck --config "$poi" --set time=
check set_section_map "--set sph|whole section" -- solver_ck --config "$poi" --set 'sph={kernel: quintic}'
check set_over_section "--set sph|is a section" -- solver_ck --config "$poi" --set sph=3
check set_unknown_section "--set nosuch.key|unknown key 'nosuch'" -- solver_ck --config "$poi" --set nosuch.key=1
check set_infinite "--set sph.sound_speed|finite" -- solver_ck --config "$poi" --set sph.sound_speed=.inf
check set_dt_forever "--set time.dt|steps" -- solver_ck --config "$poi" --set time.dt=1e-300
check set_t_end_forever "--set time.t_end|steps" -- solver_ck --config "$poi" --set time.t_end=1e300
check set_alias "--set sph.kernel|aliases" -- solver_ck --config "$poi" --set 'sph.kernel=[&a x, *a]'
check set_long_value "--set sph.kernel|(5000 characters)" -- solver_ck --config "$poi" --set "sph.kernel=$long"
check summary_folder_missing "--summary-json /no/such/dir/s.json|does not exist" -- "$bin/solver_node" --lcm-url memq:// --config "$poi" --summary-json /no/such/dir/s.json
check profile_csv_is_folder "--profile-csv $cfgdir|is a folder" -- "$bin/solver_node" --lcm-url memq:// --config "$poi" --profile-csv "$cfgdir"
ln -s /etc/hostname "$cfgdir/link.json"
check summary_is_link "--summary-json $cfgdir/link.json|symbolic link" -- "$bin/solver_node" --lcm-url memq:// --config "$poi" --summary-json "$cfgdir/link.json"

# --- the described case (case: custom; its lists read outside visit()) -----
chan=$src/config/custom_channel_cylinder.yaml
cus=$'case: custom\nforcing: {body_force: 1e-4}\ncustom:\n  domain: {width: 2e-3, height: 1e-3}\n  sides: {left: periodic, right: periodic, bottom: wall, top: wall}\n'
file c_unknown.yaml "$cus"$'  solids: [{shape: circle, centre: [1e-3, 5e-4], radius: 2e-4}, {shape: circle, centre: [5e-4, 5e-4], radus: 1e-4}]\n'
check custom_unknown_key "c_unknown.yaml|custom.solids[1].radus|unknown key" -- solver_ck --config "$cfgdir/c_unknown.yaml"
file c_type.yaml "$cus"$'  solids: [{shape: circle, centre: [1e-3, 5e-4], radius: wide}]\n'
check custom_wrong_type "c_type.yaml|custom.solids[0].radius|expected a finite number" -- solver_ck --config "$cfgdir/c_type.yaml"
file c_overlap.yaml "$cus"$'  solids:\n    - {shape: circle, centre: [1e-3, 5e-4], radius: 2e-4}\n    - {shape: polygon, vertices: [[1.1e-3, 3e-4], [1.7e-3, 3e-4], [1.4e-3, 8e-4]]}\n'
check custom_overlap "c_overlap.yaml|custom.solids[1]|overlaps custom.solids[0]" -- solver_ck --config "$cfgdir/c_overlap.yaml"
file c_outside.yaml "$cus"$'  solids: [{shape: rectangle, x0: 1e-3, x1: 1.5e-3, y0: 8e-4, y1: 1.2e-3}]\n'
check custom_outside "c_outside.yaml|custom.solids[0]|outside the domain" -- solver_ck --config "$cfgdir/c_outside.yaml"
file c_thin.yaml "$cus"$'  solids: [{shape: rectangle, x0: 1e-3, x1: 1.05e-3, y0: 2e-4, y1: 8e-4}]\n'
check custom_thin "c_thin.yaml|custom.solids[0]|too thin for the kernel" -- solver_ck --config "$cfgdir/c_thin.yaml"
check custom_periodic_faces_wall "custom_channel_cylinder.yaml|custom.sides.bottom|periodic side faces a wall" -- solver_ck --config "$chan" --set custom.sides.top=periodic
file c_nocsv.yaml "$cus"$'  solids: [{shape: circles_csv, file: no_such.csv}]\n'
check custom_csv_missing "c_nocsv.yaml|custom.solids[0].file|cannot open the CSV file|no_such.csv" -- solver_ck --config "$cfgdir/c_nocsv.yaml"
printf 'x,y,r\n5e-4,5e-4,1.5e-4\n1.5e-3,5e-4,abc\n' > "$cfgdir/c_bad.csv"
file c_badcsv.yaml "$cus"$'  solids: [{shape: circles_csv, file: c_bad.csv}]\n'
check custom_csv_malformed "c_badcsv.yaml|custom.solids[0].file|c_bad.csv line 3|expected x,y,r" -- solver_ck --config "$cfgdir/c_badcsv.yaml"

# --- monitor and logger parameters -----------------------------------------
monitor() { "$bin/monitor_node" --lcm-url memq:// --quiet "$@"; }
logger() { "$bin/logger_node" --lcm-url memq:// --runs-root "$out/runs" "$@"; }
file m_dup.yaml $'timeout: 1\ntimeout: 2\n'
check monitor_params_duplicate "m_dup.yaml|'timeout' given twice" -- monitor --params "$cfgdir/m_dup.yaml"
file m_maybe.yaml $'quiet: maybe\n'
check monitor_params_bool "m_maybe.yaml|key 'quiet'|expected true or false, got 'maybe'" -- monitor --params "$cfgdir/m_maybe.yaml"
check monitor_set_hex "--set run-id|expected an integer" -- monitor --set run-id=0x10
check monitor_set_infinite "--set timeout|finite" -- monitor --set timeout=.inf
check monitor_summary_folder_missing "--summary-json /no/such/m.json|does not exist" -- monitor --summary-json /no/such/m.json
printf x > "$tmp/afile"
check monitor_csv_under_file "--csv $tmp/afile/csv|is not a folder" -- monitor --csv "$tmp/afile/csv"
file l_dup.yaml $'exit-when-done: true\nexit-when-done: false\n'
check logger_params_duplicate "l_dup.yaml|given twice" -- logger --params "$cfgdir/l_dup.yaml"
file l_bool.yaml $'exit-when-done: on\n'
check logger_params_bool "l_bool.yaml|expected true or false, got 'on'" -- logger --params "$cfgdir/l_bool.yaml"

# --- launch files (run.root is $out/runs: must not appear) ------------------
launch() { "$bin/sph_launch" "$@"; }
lf() {  # lf NAME SOLVER_EXTRA NODE_EXTRA: a launch file with one solver node
  printf 'run:\n  root: %s/runs\n  config: %s\n%snodes:\n  - name: solver\n    exec: solver_node\n    params: %s\n    required: true\n%s' \
    "$out" "$poi" "$2" "$poi" "$3" > "$cfgdir/$1"
}
lf l_unknown.yaml "" $'    colour: red\n'
check launch_unknown_key "l_unknown.yaml|nodes[0].colour|unknown" -- launch "$cfgdir/l_unknown.yaml"
lf l_bool.yaml "" $'    wait_ready: maybe\n'
check launch_wrong_type "l_bool.yaml|nodes[0].wait_ready|expected true or false" -- launch "$cfgdir/l_bool.yaml"
lf l_exec.yaml "" $'    respawn_delay: -1\n'
check launch_out_of_range "l_exec.yaml|nodes[0].respawn_delay|expected" -- launch "$cfgdir/l_exec.yaml"
printf 'run:\n  root: %s/runs\nnodes:\n  - name: solver\n    exec: no_such_program_xyz\n' "$out" > "$cfgdir/l_noexec.yaml"
check launch_exec_not_found "l_noexec.yaml|nodes[0].exec|no_such_program_xyz" -- launch "$cfgdir/l_noexec.yaml"
printf 'run:\n  root: %s/runs\nnodes:\n  - name: solver\n    exec: solver_node\n    params: /no/such/params.yaml\n' "$out" > "$cfgdir/l_params.yaml"
check launch_params_missing "l_params.yaml|nodes[0].params|/no/such/params.yaml" -- launch "$cfgdir/l_params.yaml"
printf 'run:\n  root: %s/runs\n  config: %s\nnodes:\n  - name: solver\n    exec: solver_node\n    params: %s\n' "$out" "$cfgdir/unknown_nested.yaml" "$cfgdir/unknown_nested.yaml" > "$cfgdir/l_badcfg.yaml"
check launch_config_invalid "unknown_nested.yaml|sph.pressure_gradeint|unknown key" -- launch "$cfgdir/l_badcfg.yaml"
printf 'run:\n  root: %s/runs\nnodes:\n  - name: a\n    exec: solver_node\n  - name: a\n    exec: solver_node\n' "$out" > "$cfgdir/l_dup.yaml"
check launch_duplicate_name "l_dup.yaml|nodes[1].name|a" -- launch "$cfgdir/l_dup.yaml"
printf 'run:\n  root: %s/runs\nnodes:\n  - name: s\n    exec: solver_node\n    args: ["${nope}"]\n' "$out" > "$cfgdir/l_var.yaml"
check launch_unknown_variable "l_var.yaml|nodes[0].args[0]|nope" -- launch "$cfgdir/l_var.yaml"
printf 'run:\n  root: %s/runs\nnodes: [\n' "$out" > "$cfgdir/l_malformed.yaml"
check launch_malformed_yaml "l_malformed.yaml|line" -- launch "$cfgdir/l_malformed.yaml"
check launch_missing_file "/no/such/launch.yaml" -- launch /no/such/launch.yaml
check launch_directory "$cfgdir" -- launch "$cfgdir"
lf l_ok.yaml "" ""
check launch_set_unknown_node "--set|nobody" -- launch "$cfgdir/l_ok.yaml" --set nobody:sph.kernel=quintic
check launch_set_bad_override "sph.nope|unknown key" -- launch "$cfgdir/l_ok.yaml" --set solver:sph.nope=1
check launch_set_out_of_range "--set sph.h_over_dx|expected" -- launch "$cfgdir/l_ok.yaml" --set solver:sph.h_over_dx=0
check launch_lcm_url_ttl "ttl" -- launch "$cfgdir/l_ok.yaml" --lcm-url 'udpm://239.255.76.67:7667?ttl=1'
lf l_yes.yaml "" $'    wait_ready: yes\n'
check launch_bool_yes "l_yes.yaml|nodes[0].wait_ready|expected true or false, got 'yes'" -- launch "$cfgdir/l_yes.yaml"
lf l_hex.yaml "" $'    respawn_max: 0x10\n'
check launch_hex_integer "l_hex.yaml|nodes[0].respawn_max|expected an integer" -- launch "$cfgdir/l_hex.yaml"
lf l_inf.yaml "" $'    stop_grace: .inf\n'
check launch_infinite "l_inf.yaml|nodes[0].stop_grace|expected a finite number" -- launch "$cfgdir/l_inf.yaml"
lf l_env_ttl.yaml "" $'    env: {LCM_DEFAULT_URL: "udpm://239.255.76.67:7667?ttl=5"}\n'
check launch_env_url_ttl "l_env_ttl.yaml|nodes[0].env.LCM_DEFAULT_URL|ttl=5" -- launch "$cfgdir/l_env_ttl.yaml"
lf l_name_nl.yaml $'  name: "a\\nb"\n' ""
check launch_run_name_newline "l_name_nl.yaml|run.name|control character" -- launch "$cfgdir/l_name_nl.yaml"
printf 'run:\n  root: %s/runs\nrun:\n  root: x\nnodes: []\n' "$out" > "$cfgdir/l_dupkey.yaml"
check launch_duplicate_key "l_dupkey.yaml|'run' given twice" -- launch "$cfgdir/l_dupkey.yaml"
printf 'run: &r\n  root: %s/runs\nnodes:\n  - name: s\n    exec: solver_node\n    env: *r\n' "$out" > "$cfgdir/l_alias.yaml"
check launch_alias "l_alias.yaml|aliases" -- launch "$cfgdir/l_alias.yaml"

echo "bad input: $pass passed, $fail failed, $((pass + fail)) cases"
[ $((pass + fail)) -ge 80 ] || { echo "FAIL: fewer than 80 cases"; exit 1; }
[ $fail = 0 ]
