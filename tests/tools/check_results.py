"""check_results.py SWEEP_DIR: every row of results.csv equals its run's own
solver_summary.json (float fields to the last bit, as written by repr)."""
import csv
import json
import math
import os
import sys

sweep_dir = sys.argv[1]
with open(os.path.join(sweep_dir, "results.csv"), newline="") as f:
    rows = list(csv.DictReader(f))
record = json.load(open(os.path.join(sweep_dir, "sweep.json")))
assert len(rows) == len(record["points"]), (len(rows), len(record["points"]))
bad = 0
for row in rows:
    summary = json.load(open(os.path.join(sweep_dir, row["run"], "solver_summary.json")))
    for key, text in row.items():
        if key == "run" or key.count("."):
            continue
        want = summary.get(key)
        if want is None:
            ok = text == ""
        elif isinstance(want, str):
            ok = text == want
        else:
            ok = math.isclose(float(text), float(want), rel_tol=0, abs_tol=0)
        if not ok:
            bad += 1
            print(f"{row['run']}: {key}: csv {text!r} vs summary {want!r}")
    for a in record["axes"]:  # the axis value the point ran with is in the run's launch record
        sets = open(os.path.join(sweep_dir, row["run"], "launch.yaml")).read()
        if f"solver:{a['key']}={row[a['key']]}" not in sets:
            bad += 1
            print(f"{row['run']}: {a['key']}={row[a['key']]} not in its launch.yaml")
print(f"check_results: {len(rows)} rows, {bad} mismatches")
sys.exit(1 if bad else 0)
