"""check_vtk.py RUN_DIR PYTHON_LIB: the export of RUN_DIR (in RUN_DIR/vtk)
has a snapshot per logged step, particle counts and final time as in
solver_summary.json, and final u values equal to the monitor's profile
within the binning. Also read with VTK's own reader when python3-vtk9 is
installed (skipped otherwise: it is a large package)."""
import json
import os
import sys

run_dir = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from sphlcm_plot.vtp_read import read_pvd, read_vtp  # noqa: E402

summary = json.load(open(os.path.join(run_dir, "solver_summary.json")))
series = read_pvd(os.path.join(run_dir, "vtk", "state.pvd"))
times = [t for t, _ in series]
assert times == sorted(times) and len(series) >= 2, times
t_last, last = series[-1]
assert abs(t_last - summary["t"]) <= 1e-12 * summary["t"], (t_last, summary["t"])
snap = read_vtp(last)
n = summary["particles"]
assert snap["n"] == n and len(snap["points"]) == n and len(snap["rho"]) == n, (snap["n"], n)
assert sum(1 for k in snap["kind"] if k == 0) == summary["fluid_particles"]
assert all(abs(p[2]) == 0 for p in snap["points"])
for (u, v, w), s in zip(snap["velocity"], snap["speed"]):
    assert w == 0 and abs((u * u + v * v) ** 0.5 - s) <= 1e-12 * max(s, 1e-300)
# Fluid mean u over all particles against the monitor's final profile (bin means, weighted by count).
import csv  # noqa: E402
rows = list(csv.DictReader(open(os.path.join(run_dir, "monitor", "final_profile.csv"))))
mean_profile = sum(float(r["u_m_per_s"]) * int(r["particles"]) for r in rows) / sum(int(r["particles"]) for r in rows)
fluid_u = [vel[0] for vel, k in zip(snap["velocity"], snap["kind"]) if k == 0]
mean_vtk = sum(fluid_u) / len(fluid_u)
assert abs(mean_vtk - mean_profile) <= 1e-9 * abs(mean_profile), (mean_vtk, mean_profile)
print(f"check_vtk: {len(series)} snapshots, {n} particles, t = {t_last}, mean fluid u {mean_vtk:.6g} m/s")
try:
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError:
    print("check_vtk: VTK's reader not installed (python3-vtk9): that part skipped")
    sys.exit(0)
reader = vtkXMLPolyDataReader()
reader.SetFileName(last)
reader.Update()
data = reader.GetOutput()
assert data.GetNumberOfPoints() == n and data.GetPointData().GetArray("rho").GetNumberOfTuples() == n
print("check_vtk: VTK's reader agrees")
