#!/usr/bin/env bash
# Soak: two launches side by side on one bus (same port, run 2 remapped on
# every node) plus a flood of hostile traffic on both runs' channels, in one
# private network namespace. Each monitor's errors must equal its own
# solver's summary (1e-6 relative) and its counts must show the junk.
# Label validation;soak (about a minute on a loaded 2-core machine).
source "$(dirname "$0")/common.sh"
port=7711
url="udpm://239.255.76.67:$port?ttl=0"
mk() {  # mk FILE PREFIX: poiseuille launch file, every channel remapped to PREFIX_* on every node
  python3 - "$src/launch/poiseuille.yaml" "$1" "$2" "$src" <<'PY'
import sys
text = open(sys.argv[1]).read().replace("../", sys.argv[4] + "/")
if sys.argv[3]:
    chans = ["RUN_INFO", "STATE", "DIAGNOSTICS", "LATTICE_FLOW", "MONITOR", "HEARTBEAT"]
    remap = "    remaps: {" + ", ".join(f"SPH_{c}: {sys.argv[3]}_{c}" for c in chans) + "}\n"
    text = "".join(l + (remap if l.startswith("    exec:") else "") for l in text.splitlines(True))
open(sys.argv[2], "w").write(text)
PY
}
mk "$tmp/a.yaml" ""
mk "$tmp/b.yaml" "RUN2"
[ "$(grep -c remaps "$tmp/b.yaml")" = 3 ] || { cat "$tmp/b.yaml"; exit 1; }
unshare -n bash -s "$bin" "$tmp" "$url" "$here" "$port" <<'INNER'
set -euo pipefail
bin=$1; tmp=$2; url=$3; here=$4; port=$5
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
common=(--lcm-url "$url" --set solver:geometry.particles_across=12 --set solver:time.t_end=15 --set solver:output.state_every=200)
"$bin/sph_launch" "$tmp/a.yaml" --run-dir "$tmp/run_a" "${common[@]}" > "$tmp/a.out" 2>&1 & a=$!
"$bin/sph_launch" "$tmp/b.yaml" --run-dir "$tmp/run_b" "${common[@]}" \
  --set solver:sph.pressure_gradient=symmetric > "$tmp/b.out" 2>&1 & b=$!
sleep 1
python3 "$here/flood.py" 239.255.76.67 "$port" 60 1500 SPH_STATE SPH_RUN_INFO SPH_DIAGNOSTICS SPH_HEARTBEAT \
  RUN2_STATE RUN2_RUN_INFO RUN2_DIAGNOSTICS RUN2_HEARTBEAT GARBAGE > "$tmp/flood.out" 2>&1 & f=$!
ra=0; wait $a || ra=$?; rb=0; wait $b || rb=$?
kill $f 2>/dev/null || true; wait $f 2>/dev/null || true
echo "launch a exit $ra, launch b exit $rb"
[ $ra = 0 ] && [ $rb = 0 ] || { tail -20 "$tmp/a.out" "$tmp/b.out"; exit 1; }
INNER
cat "$tmp/flood.out" 2>/dev/null || true
fail=0
for r in a b; do
  d=$tmp/run_$r
  python3 - "$d/solver_summary.json" "$d/monitor_summary.json" "$d/manifest.json" "$r" <<'PY' || fail=1
import json, sys
s, m, man = (json.load(open(p)) for p in sys.argv[1:4])
keys = ["l2_rel", "linf_rel", "max_density_variation"]
bad = [k for k in keys if abs(s[k] - m[k]) > 1e-6 * max(abs(s[k]), abs(m[k]))]
print(f"run {sys.argv[4]}: run_id {s['run_id']} formulation {s['formulation']}; monitor status {m['status']}, "
      f"messages_bad {m['messages_bad']}, foreign_run {m.get('messages_foreign_run')}, "
      f"snapshots complete {m['snapshots_complete']} incomplete {m['snapshots_incomplete']}; manifest {man['status']}")
for k in keys:
    print(f"  {k}: solver {s[k]!r} monitor {m[k]!r}")
ok = not bad and m["status"] == "ok" and m["messages_bad"] > 0
sys.exit(0 if ok else f"FAIL: {bad or 'status/counts'}")
PY
done
[ "$(field "$tmp/run_a/solver_summary.json" run_id)" != "$(field "$tmp/run_b/solver_summary.json" run_id)" ] || fail=1
[ $fail = 0 ] && echo "soak: ok"
exit $fail
