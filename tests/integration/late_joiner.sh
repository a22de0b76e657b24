#!/usr/bin/env bash
# The monitor starts after the solver has published its first run info and
# snapshots; it must pick the run up from the repeated run info and still
# report the solver's final errors.
source "$(dirname "$0")/common.sh"
cfg=$src/config/poiseuille.yaml
unshare -n bash -s "$bin" "$cfg" "$tmp" <<'INNER'
set -euo pipefail
bin=$1; cfg=$2; tmp=$3
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0"
"$bin/solver_node" --config "$cfg" --no-progress --set geometry.particles_across=12 \
  --set time.t_end=1.5 --set output.state_every=50 --set output.run_info_period=0.5 \
  --set time.dt=1e-4 --summary-json "$tmp/solver.json" > "$tmp/solver.out" 2>&1 &
solver=$!
sleep 1.0   # the first run info and snapshots are gone by now (the run takes ~5-10 s)
"$bin/monitor_node" --quiet --timeout 60 --summary-json "$tmp/monitor.json" > "$tmp/monitor.out" 2>&1
wait $solver
INNER
echo "late monitor vs solver:"
same "$tmp/solver.json" "$tmp/monitor.json" l2_rel linf_rel max_density_variation
echo "late_joiner: ok"
