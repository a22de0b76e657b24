#!/usr/bin/env bash
# A diverging run under the launcher (a body force 1e4 times the case's at
# its original sound speed: the flow goes supersonic and compresses): the solver checks every step, so the
# step it stops at is the first whose density variation is past the limit;
# diagnostics and heartbeat say "diverged" (ERROR); sph_launch exits 3; the
# log keeps a complete snapshot of the final step.
source "$(dirname "$0")/common.sh"
run=$tmp/run
limit=0.25  # the default limits.max_density_variation
rc=0
"$bin/sph_launch" "$src/launch/poiseuille.yaml" --isolate --run-dir "$run" \
  --set solver:geometry.particles_across=12 --set solver:time.t_end=100 \
  --set solver:forcing.body_force=1 --set solver:sph.sound_speed=3e-3 --set solver:output.diagnostics_every=1 \
  --set solver:output.state_every=50 > "$tmp/launch.out" 2>&1 || rc=$?
echo "sph_launch exit $rc"
[ $rc = 3 ] || { cat "$tmp/launch.out"; echo "FAIL: want 3"; exit 1; }
grep -q "diverged at step" "$run/solver.log" || { echo "FAIL: no divergence message"; exit 1; }
python3 - "$run/run.lcmlog" "$limit" <<'PY'
import lcmlog, sys
evs = lcmlog.events(sys.argv[1]); limit = float(sys.argv[2])
diags = [lcmlog.diagnostics(b) for _, _, ch, b in evs if ch == "SPH_DIAGNOSTICS"]
final = max(d["step"] for d in diags)
past = [d["step"] for d in diags if d["max_density_variation"] > limit]
print("max_density_variation by step:", [f"{d['step']}:{d['max_density_variation']:.3g}" for d in diags][-6:])
print(f"diagnostics for {len(diags)} steps; final step {final}; first past the limit {min(past)}")
assert min(past) == final, "the solver went on past the limit"
steps = sorted({d["step"] for d in diags})
assert steps[-10:] == list(range(final - 9, final + 1)), "a step's diagnostics is missing"
snaps = lcmlog.complete_snapshots(evs)
assert final in snaps, f"no complete snapshot of the final step {final} in the log: {sorted(snaps)}"
hb = [lcmlog.heartbeat(b) for _, _, ch, b in evs if ch == "SPH_HEARTBEAT"]
solver = [h for h in hb if h["node"] == "solver_node"]
assert solver and solver[-1]["state"] == 4 and "diverged" in solver[-1]["text"], solver[-3:]
print("final snapshot in the log; last solver heartbeat:", solver[-1]["state"], solver[-1]["text"])
PY
echo "manifest status: $(field "$run/manifest.json" status), monitor status: $(field "$run/monitor_summary.json" status)"
[ "$(field "$run/solver_summary.json" status)" = diverged ]
echo "diverge: ok"
