#!/usr/bin/env bash
# solver_node command line: bad input exits 2 naming the key, creates nothing.
set -u
bin=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
expect() {  # expect CODE TEXT -- ARGS...
  local code=$1 text=$2; shift 3
  out=$("$bin" --lcm-url memq:// --no-progress --summary-json "$tmp/s.json" "$@" 2>&1); rc=$?
  if [ "$rc" != "$code" ] || ! grep -qF -- "$text" <<<"$out"; then
    echo "FAIL: $* -> rc=$rc (want $code), output: $out"; fail=1
  else
    echo "ok: $* -> $rc"
  fi
}
cfg=$src/config/poiseuille.yaml
expect 2 "--set sph.nope: unknown key" -- --config "$cfg" --set sph.nope=1
expect 2 "--set sph.sound_speed: expected a value > 0" -- --config "$cfg" --set sph.sound_speed=-1
expect 2 "/no/such.yaml: cannot open" -- --config /no/such.yaml
printf 'case: poiseuille\nsph: [1,\n' > "$tmp/bad.yaml"
expect 2 "malformed YAML" -- --config "$tmp/bad.yaml"
expect 2 "time.dt" -- --config "$cfg" --set time.dt=1
[ -e "$tmp/s.json" ] && { echo "FAIL: a summary was written for bad input"; fail=1; }
expect 0 "" -- --config "$cfg" --set geometry.particles_across=8 --set time.t_end=0.01
[ -s "$tmp/s.json" ] || { echo "FAIL: no summary after a good run"; fail=1; }
exit $fail
