#!/usr/bin/env bash
# Solver, monitor and logger as separate processes under sph_launch --isolate
# (a private network namespace, multicast on lo). Checks: the monitor's final
# errors equal the solver's summary; replaying the log through the monitor
# gives the same numbers; every snapshot step the solver published is in the log.
source "$(dirname "$0")/common.sh"
run=$tmp/run
"$bin/sph_launch" "$src/launch/poiseuille.yaml" --isolate --run-dir "$run" \
  --set solver:geometry.particles_across=12 --set solver:time.t_end=0.1 \
  --set solver:output.state_every=10 > "$tmp/launch.out" 2>&1 || { cat "$tmp/launch.out"; exit 1; }
for f in run.lcmlog manifest.json solver_summary.json monitor_summary.json solver.log monitor.log logger.log; do
  [ -e "$run/$f" ] || { echo "missing $run/$f"; ls -l "$run"; cat "$tmp/launch.out"; exit 1; }
done
for f in run.lcmlog manifest.json solver_summary.json monitor_summary.json; do
  [ -s "$run/$f" ] || { echo "empty $run/$f"; exit 1; }
done
keys="l2_rel linf_rel max_density_variation"
echo "live monitor vs solver:"; same "$run/solver_summary.json" "$run/monitor_summary.json" $keys
[ "$(field "$run/monitor_summary.json" status)" = ok ] || { echo "monitor status not ok"; exit 1; }

"$bin/monitor_node" --lcm-url "file://$run/run.lcmlog?speed=0" --quiet \
  --summary-json "$tmp/replay.json" --csv "$tmp/replay" > "$tmp/replay.out" 2>&1 || { cat "$tmp/replay.out"; exit 1; }
echo "replay vs solver:"; same "$run/solver_summary.json" "$tmp/replay.json" $keys

# Published snapshot steps: 0, every state_every, and the last step.
steps=$(field "$run/solver_summary.json" steps)
expected=$(python3 -c "s=$steps; print(sorted(set(list(range(0, s + 1, 10)) + [s])))")
logged=$(python3 -c "
import csv, sys
print(sorted({int(r['step']) for r in csv.DictReader(open(sys.argv[1]))}))" "$tmp/replay/errors_vs_time.csv")
echo "snapshot steps published: $expected"
echo "snapshot steps in the log: $logged"
[ "$expected" = "$logged" ]
[ "$(field "$run/manifest.json" status)" = complete ] || { echo "manifest status not complete"; exit 1; }

# Stock lcm-logplayer into a live monitor, in a namespace of our own.
unshare -n bash -s "$bin" "$run" "$tmp" <<'INNER'
set -euo pipefail
bin=$1; run=$2; tmp=$3
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0"
"$bin/monitor_node" --quiet --timeout 60 --summary-json "$tmp/played.json" > "$tmp/played.out" 2>&1 &
mon=$!
sleep 0.5
lcm-logplayer -s 1 "$run/run.lcmlog" > /dev/null
wait $mon || { cat "$tmp/played.out"; exit 1; }
INNER
echo "lcm-logplayer into a live monitor vs solver:"; same "$run/solver_summary.json" "$tmp/played.json" $keys
echo "live_system: ok"
