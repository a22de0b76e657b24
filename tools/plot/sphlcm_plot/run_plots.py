"""Figures of one run folder. Channel cases: the final profile against the
exact one and the errors against time, from the monitor's CSVs (replayed from
run.lcmlog when the folder lacks them). Cylinder lattice: |velocity| of the
final snapshot, from the VTK export (made when missing)."""
import json
import os
import subprocess

import numpy as np
from matplotlib.tri import Triangulation

from . import figures  # selects the Agg backend before pyplot loads
from .tables import column, read_csv
from .vtp_read import read_pvd, read_vtp


class PlotError(Exception):
    pass


def _run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise PlotError(f"{' '.join(cmd)} failed (exit {r.returncode}): {r.stderr.strip()}")


def monitor_csvs(run_dir, bin_dir):
    """RUN_DIR/monitor/{final_profile,errors_vs_time}.csv, replaying the log if needed."""
    csv_dir = os.path.join(run_dir, "monitor")
    wanted = [os.path.join(csv_dir, n) for n in ("final_profile.csv", "errors_vs_time.csv")]
    if not all(os.path.isfile(p) for p in wanted):
        _run([os.path.join(bin_dir, "monitor_node"), "--lcm-url",
              f"file://{os.path.join(run_dir, 'run.lcmlog')}?speed=0", "--quiet",
              "--csv", csv_dir, "--summary-json", os.path.join(run_dir, "monitor_summary.json")])
    return wanted


def final_vtp(run_dir, bin_dir):
    pvd = os.path.join(run_dir, "vtk", "state.pvd")
    if not os.path.isfile(pvd):
        _run([os.path.join(bin_dir, "sph_export_vtk"), run_dir])
    series = read_pvd(pvd)
    if not series:
        raise PlotError(f"{pvd}: no snapshot")
    return max(series)  # (t, path) of the latest


def _profile(path, out_dir, title):
    rows = read_csv(path)
    fig, ax = figures.new(title=title)
    ax = ax[0][0]
    ax.plot(column(rows, "u_exact_m_per_s"), column(rows, "y_m"), "k-", lw=1, label="exact")
    ax.plot(column(rows, "u_m_per_s"), column(rows, "y_m"), "o", ms=3, label="SPH (bin means)")
    ax.set_xlabel("u [m/s]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=8)
    return figures.save(fig, out_dir, "final_profile")


def _errors(path, out_dir, title):
    rows = [r for r in read_csv(path) if float(r["t_s"]) > 0]  # t = 0: fluid at rest, error 1 by definition
    fig, ax = figures.new(title=title)
    ax = ax[0][0]
    t = column(rows, "t_s")
    for name in ("l2_rel", "linf_rel", "max_density_variation"):
        ax.plot(t, column(rows, name), label=name)
    ax.set_yscale("log")
    ax.set_xlabel("t [s]")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", lw=0.3)
    return figures.save(fig, out_dir, "errors_vs_time")


def _fluid_triangulation(x, y):
    """Delaunay over the fluid particles, without the triangles that bridge the
    cylinder (edges much longer than the particle spacing)."""
    tri = Triangulation(x, y)
    px, py = np.asarray(x)[tri.triangles], np.asarray(y)[tri.triangles]
    edges = np.hypot(px - np.roll(px, 1, axis=1), py - np.roll(py, 1, axis=1)).max(axis=1)
    tri.set_mask(edges > 3 * np.median(edges))
    return tri


def _speed_field(run_dir, bin_dir, out_dir, title):
    t, path = final_vtp(run_dir, bin_dir)
    snap = read_vtp(path)
    kind = np.asarray(snap["kind"])
    xy = np.asarray(snap["points"])
    speed = np.asarray(snap["speed"])
    fluid, solid = kind == 0, kind != 0
    fig, ax = figures.new(title=f"{title}, t = {t:.4g} s")
    ax = ax[0][0]
    levels = np.linspace(speed[fluid].min(), speed[fluid].max(), 21)
    field = ax.tricontourf(_fluid_triangulation(xy[fluid, 0], xy[fluid, 1]), speed[fluid],
                           levels=levels, cmap="viridis")
    ax.scatter(xy[solid, 0], xy[solid, 1], s=0.5, c="0.6")
    fig.colorbar(field, ax=ax, label="|v| [m/s]", format="%.3g")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    return figures.save(fig, out_dir, "speed_field")


def _case(run_dir):
    for name in ("solver_summary.json", "manifest.json"):
        try:
            with open(os.path.join(run_dir, name)) as f:
                return json.load(f)["case"]
        except (OSError, ValueError, KeyError):
            continue
    raise PlotError(f"{run_dir}: neither solver_summary.json nor manifest.json names the case")


def plot_run(run_dir, bin_dir, out_dir):
    case = _case(run_dir)
    title = f"{os.path.basename(os.path.normpath(run_dir)).replace('-', ' ')} ({case})"  # wraps at spaces
    if case == "cylinder_lattice":
        return _speed_field(run_dir, bin_dir, out_dir, title)
    profile, errors = monitor_csvs(run_dir, bin_dir)
    return _profile(profile, out_dir, title) + _errors(errors, out_dir, title)
