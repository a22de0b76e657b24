#!/usr/bin/env python3
"""Runs the channel validation grid with solver_node and prints a Markdown table.

Each row is one solver_node run (its exact command is printed beside it);
l2_rel and linf_rel are the errors of the binned profile against the exact
transient solution at t_end (physics.md sec. 3). Standard library only.

usage: tools/channel_table.py [--case poiseuille] [--across 20 50]
       [--factors 1 4 16] [--jobs 1] [--out DIR] [--set key=value ...]
"""
import argparse
import itertools
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default="poiseuille")
    ap.add_argument("--across", type=int, nargs="+", default=[20, 50])
    ap.add_argument("--factors", type=float, nargs="+", default=[1, 4, 16],
                    help="sound speed as multiples of Morris's rule")
    ap.add_argument("--formulations", nargs="+", default=["symmetric", "asymmetric", "difference"])
    ap.add_argument("--walls", nargs="+", default=["morris", "adami"])
    ap.add_argument("--densities", nargs="+", default=["summation", "continuity"])
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "channel_table"))
    ap.add_argument("--set", action="append", default=[], dest="overrides")
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin", "solver_node"))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    config = os.path.join("config", args.case + ".yaml")

    points = list(itertools.product(args.across, args.factors, args.walls, args.densities,
                                    args.formulations))

    def run(point):
        across, factor, wall, density, pg = point
        tag = f"{args.case}-n{across}-c{factor:g}-{wall}-{density}-{pg}"
        summary = os.path.join(args.out, tag + ".json")
        sets = [f"geometry.particles_across={across}", f"sph.sound_speed_factor={factor:g}",
                f"sph.wall={wall}", f"sph.density={density}", f"sph.pressure_gradient={pg}"]
        sets += args.overrides
        cmd = ["build/bin/solver_node", "--config", config, "--lcm-url", "memq://",
               "--no-progress"]
        for s in sets:
            cmd += ["--set", s]
        shown = " ".join(cmd)
        if not os.path.exists(summary):
            env = dict(os.environ, OMP_NUM_THREADS="1")
            real = [args.bin] + cmd[1:] + ["--summary-json", summary]
            proc = subprocess.run(real, cwd=ROOT, env=env, capture_output=True, text=True)
            if proc.returncode not in (0, 3):
                sys.stderr.write(proc.stderr)
                raise SystemExit(f"failed: {shown}")
        with open(summary) as f:
            return point, json.load(f), shown

    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = list(pool.map(run, points))

    print(f"| across | c [m/s] | c / rule | wall | density | formulation | l2_rel | linf_rel "
          f"| max drho/rho0 | steps | status | command |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for (across, factor, wall, density, pg), s, shown in results:
        print(f"| {across} | {s['sound_speed']:.3g} | {factor:g} | {wall} | {density} | {pg} "
              f"| {s.get('l2_rel', float('nan')):.4f} | {s.get('linf_rel', float('nan')):.4f} "
              f"| {s['max_density_variation']:.2e} | {s['steps']} | {s['status']} | `{shown}` |")


if __name__ == "__main__":
    main()
