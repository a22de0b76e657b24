"""sph_sweep_table SWEEP_DIR --value COLUMN --cols AXIS [--where AXIS=VALUE]...

A Markdown pivot of a sweep's results.csv: one row per combination of the
axes not in --cols or --where, one column per value of --cols, cells the
chosen result (4 significant digits; "diverged"/"failed" where the point has
no number). The tables of docs/results.md are made with it.
"""
import argparse
import csv
import itertools
import json
import os


def _cell(row, value):
    if row is None:
        return ""
    if row["status"] != "ok" or row[value] == "":
        return row["status"]
    return f"{float(row[value]):.4g}"


def main(argv):
    ap = argparse.ArgumentParser(prog="sph_sweep_table", description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="\n".join(__doc__.splitlines()[1:]))
    ap.add_argument("sweep_dir")
    ap.add_argument("--value", required=True, help="results.csv column, e.g. l2_rel")
    ap.add_argument("--cols", required=True, help="axis whose values become the columns")
    ap.add_argument("--where", action="append", default=[], help="AXIS=VALUE: only these points")
    args = ap.parse_args(argv)
    with open(os.path.join(args.sweep_dir, "sweep.json")) as f:
        axes = {a["key"]: [str(v) for v in a["values"]] for a in json.load(f)["axes"]}
    with open(os.path.join(args.sweep_dir, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    where = dict(w.split("=", 1) for w in args.where)
    for key in [args.cols, *where]:
        if key not in axes:
            ap.error(f"{key}: not an axis of this sweep (axes: {', '.join(axes)})")
    if args.value not in rows[0]:
        ap.error(f"--value {args.value}: not a results.csv column")
    row_axes = [k for k in axes if k != args.cols and k not in where]
    index = {tuple(r[k] for k in axes): r for r in rows}
    short = lambda k: k.rsplit(".", 1)[-1]  # noqa: E731
    print(f"{args.value}" + (f" ({', '.join(f'{short(k)} {v}' for k, v in where.items())})" if where else ""))
    print()
    print("| " + " | ".join([short(k) for k in row_axes] + [f"{short(args.cols)} {v}" for v in axes[args.cols]]) + " |")
    print("|" + "---|" * (len(row_axes) + len(axes[args.cols])))
    for combo in itertools.product(*(axes[k] for k in row_axes)):
        fixed = dict(zip(row_axes, combo), **where)
        cells = [_cell(index.get(tuple(fixed.get(k, v) for k in axes)), args.value)
                 for v in axes[args.cols]]
        print("| " + " | ".join(list(combo) + cells) + " |")
    return 0
