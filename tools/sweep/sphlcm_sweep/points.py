"""The points of a sweep: every combination of the axis values, each with a
folder name (tag) built from its axis values, e.g.
pressure_gradient_symmetric-sound_speed_factor_4."""
import itertools
import re
from dataclasses import dataclass

from .sweep_file import SweepError, format_value


@dataclass
class Point:
    tag: str       # run folder name under DIR/runs
    values: dict   # axis key -> value
    sets: list     # "key=value" for solver_node: fixed ones, then the axes


def _short_names(keys):
    """Last component of each key (sound_speed_factor), the full key where two collide."""
    leaves = [k.rsplit(".", 1)[-1] for k in keys]
    return {k: (leaf if leaves.count(leaf) == 1 else k) for k, leaf in zip(keys, leaves)}


def _safe(text):
    return re.sub(r"[^A-Za-z0-9.+]+", "_", text)


def expand(sweep):
    keys = list(sweep.axes)
    names = _short_names(keys)
    fixed = [f"{k}={format_value(v)}" for k, v in sweep.fixed.items()]
    points, seen = [], {}
    for combo in itertools.product(*(sweep.axes[k] for k in keys)):
        values = dict(zip(keys, combo))
        tag = "-".join(f"{_safe(names[k])}_{_safe(format_value(v))}" for k, v in values.items())
        if tag in seen:
            raise SweepError(f"{sweep.path}: key 'axes': points {seen[tag]} and {values} "
                             f"get the same folder name {tag}")
        seen[tag] = values
        sets = fixed + [f"{k}={format_value(v)}" for k, v in values.items()]
        points.append(Point(tag, values, sets))
    return points
