"""results.csv and results.md: one row per point, the axis values and then
the solver summary's result fields (blank where a case has none)."""
import csv
import os

from .run_dir import SOLVER_SUMMARY, read_json
from .sweep_file import format_value

SUMMARY_COLUMNS = [
    "status", "l2_rel", "linf_rel", "max_density_variation", "residual_mean", "residual_max",
    "particles", "steps", "wall_s", "sound_speed",
    # cylinder lattice only
    "superficial_velocity", "drag_coefficient_K", "drag_coefficient_pair_force", "permeability", "steady_state_change",
    # channels and lattice: the flux's spread over the last third of the run
    "flux_spread_last_third",
    # taylor_green only
    "decay_rate_error", "l1_velocity", "l1_pressure",
    # cavity only
    "ghia_u_max_error", "ghia_v_max_error", "u_centre_spread_last_third",
]


def _cell(value):
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)  # full precision: the CSV is what plots and checks read
    return format_value(value)


def rows(sweep, points, runs_dir, failures):
    """Header, then one list of strings per point."""
    header = list(sweep.axes) + SUMMARY_COLUMNS + ["run"]
    out = [header]
    for p in points:
        summary = read_json(os.path.join(runs_dir, p.tag, SOLVER_SUMMARY)) or {}
        if p.tag in failures:
            summary = {"status": failures[p.tag]}
        cells = [format_value(p.values[k]) for k in sweep.axes]
        cells += [_cell(summary.get(c)) for c in SUMMARY_COLUMNS]
        out.append(cells + [os.path.join("runs", p.tag)])
    return out


def _short(text):
    try:
        return f"{float(text):.4g}" if "." in text or "e" in text else text
    except ValueError:
        return text


def write(out_dir, table, command):
    tmp = os.path.join(out_dir, "results.csv.tmp")
    with open(tmp, "w", newline="") as f:
        csv.writer(f).writerows(table)
    os.replace(tmp, os.path.join(out_dir, "results.csv"))
    header, body = table[0], table[1:]
    lines = [f"Command: `{command}`", "",
             "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(_short(c) for c in row) + " |" for row in body]
    with open(os.path.join(out_dir, "results.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
