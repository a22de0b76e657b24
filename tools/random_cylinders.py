#!/usr/bin/env python3
"""Writes N non-overlapping cylinders (x,y,r per row) at random in a square
periodic box, for the described case's `circles_csv` solid (docs/physics.md
sec. 21). Random sequential placement: a candidate is kept when it lies inside
the box and clears every kept cylinder, periodic images included, by `gap`.

    tools/random_cylinders.py > config/random_cylinders_20.csv

regenerates the shipped file (the defaults; the seed fixes the draw)."""
import argparse
import math
import random


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=20)
    ap.add_argument("--box", type=float, default=1e-3, help="box side [m]")
    ap.add_argument("--radius", type=float, default=6e-5, help="cylinder radius [m]")
    ap.add_argument("--gap", type=float, default=3e-5, help="least surface-to-surface gap [m]")
    ap.add_argument("--seed", type=int, default=20)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    kept = []
    for _ in range(100000):
        if len(kept) == a.count:
            break
        x = rng.uniform(a.radius, a.box - a.radius)
        y = rng.uniform(a.radius, a.box - a.radius)
        def clear(c):
            dx = abs(x - c[0]) % a.box
            dy = abs(y - c[1]) % a.box
            return math.hypot(min(dx, a.box - dx), min(dy, a.box - dy)) >= 2 * a.radius + a.gap
        if all(clear(c) for c in kept):
            kept.append((x, y))
    if len(kept) < a.count:
        raise SystemExit(f"placed only {len(kept)} of {a.count} cylinders")
    print("x,y,r")
    for x, y in kept:
        print(f"{x:.6e},{y:.6e},{a.radius:.6e}")


if __name__ == "__main__":
    main()
