"""What a point's run folder holds from an earlier sweep: a finished result
(kept), a result for other settings (stale) or a half-finished run (partial).
Unusable folders are renamed aside, never deleted."""
import json
import os

import yaml

FINISHED = ("ok", "diverged")  # diverged is a result too: exit 3, summary written
SOLVER_SUMMARY = "solver_summary.json"


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _launch_sets(run_dir):
    """The --set options sph_launch recorded in the folder's launch.yaml."""
    try:
        with open(os.path.join(run_dir, "launch.yaml")) as f:
            return yaml.safe_load(f).get("sets")
    except (OSError, yaml.YAMLError, AttributeError):
        return None


def launch_sets(point):
    return [f"solver:{s}" for s in point.sets]


def state(run_dir, point):
    """'missing', 'done', 'stale' or 'partial'."""
    if not os.path.lexists(run_dir):
        return "missing"
    summary = read_json(os.path.join(run_dir, SOLVER_SUMMARY))
    if not summary or summary.get("status") not in FINISHED:
        return "partial"
    return "done" if _launch_sets(run_dir) == launch_sets(point) else "stale"


def move_aside(run_dir, why):
    """Renames run_dir to run_dir.<why>-N with the first free N; returns the new name."""
    n = 1
    while os.path.lexists(f"{run_dir}.{why}-{n}"):
        n += 1
    os.rename(run_dir, f"{run_dir}.{why}-{n}")
    return f"{run_dir}.{why}-{n}"
