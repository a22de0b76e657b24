#!/usr/bin/env python3
"""Runs solver_node over a grid of config overrides and prints a Markdown table.

Every point is one solver_node run; its exact command is printed in the last
column, so each row can be rerun alone. Summaries are cached in --out: a point
whose summary exists is not run again. Standard library only.

example (the channel table of docs/validation.md):
  tools/run_grid.py --config config/poiseuille.yaml \\
      --axis geometry.particles_across=20 --axis sph.sound_speed_factor=1,4,16 \\
      --axis sph.wall=morris,adami --axis sph.density=summation,continuity \\
      --axis sph.pressure_gradient=symmetric,asymmetric,difference \\
      --columns sound_speed,l2_rel,linf_rel,max_density_variation,steps,status
"""
import argparse
import itertools
import json
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def fmt(v):
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="\n".join(__doc__.splitlines()[1:]))
    ap.add_argument("--config", required=True, help="case file, relative to the repository")
    ap.add_argument("--axis", action="append", default=[], help="KEY=v1,v2,... (repeatable)")
    ap.add_argument("--set", action="append", default=[], dest="fixed", help="KEY=VALUE for every point")
    ap.add_argument("--columns", default="l2_rel,linf_rel,max_density_variation,steps,status")
    ap.add_argument("--jobs", type=int, default=1, help="runs at a time (each on one thread)")
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "grid"))
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin", "solver_node"))
    args = ap.parse_args()

    axes = []
    for a in args.axis:
        key, _, values = a.partition("=")
        if not values:
            ap.error(f"--axis {a}: expected KEY=v1,v2,...")
        axes.append((key, values.split(",")))
    columns = [c for c in args.columns.split(",") if c]
    os.makedirs(args.out, exist_ok=True)
    stem = os.path.splitext(os.path.basename(args.config))[0]

    def run(values):
        sets = [f"{k}={v}" for (k, _), v in zip(axes, values)] + args.fixed
        tag = stem + "-" + "-".join(re.sub(r"[^A-Za-z0-9.]+", "_", s) for s in sets)
        summary = os.path.join(args.out, tag + ".json")
        cmd = ["build/bin/solver_node", "--config", args.config, "--lcm-url", "memq://", "--no-progress"]
        for s in sets:
            cmd += ["--set", s]
        if os.path.exists(summary):  # an interrupted run is no result: run it again
            with open(summary) as f:
                if json.load(f).get("status") == "interrupted":
                    os.remove(summary)
        if not os.path.exists(summary):
            env = dict(os.environ, OMP_NUM_THREADS="1")
            proc = subprocess.run([args.bin] + cmd[1:] + ["--summary-json", summary], cwd=ROOT,
                                  env=env, capture_output=True, text=True)
            if proc.returncode not in (0, 3):  # 3: diverged, still a result
                sys.stderr.write(proc.stderr)
                raise SystemExit(f"failed ({proc.returncode}): {' '.join(cmd)}")
        with open(summary) as f:
            return values, json.load(f), " ".join(cmd)

    points = list(itertools.product(*[v for _, v in axes]))
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = list(pool.map(run, points))

    header = [k for k, _ in axes] + columns + ["command"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for values, s, cmd in results:
        cells = list(values) + [fmt(s.get(c, "")) for c in columns] + [f"`{cmd}`"]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
