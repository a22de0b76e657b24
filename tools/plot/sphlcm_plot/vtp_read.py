"""Reads the ASCII VTK PolyData (.vtp) and collection (.pvd) files
sph_export_vtk writes: enough for plots and tests, not a general VTK reader."""
import os
import xml.etree.ElementTree as ET


def _values(array):
    kind = int if array.get("type", "").startswith(("Int", "UInt")) else float
    flat = [kind(v) for v in (array.text or "").split()]
    k = int(array.get("NumberOfComponents", "1"))
    return flat if k == 1 else [flat[i:i + k] for i in range(0, len(flat), k)]


def read_vtp(path):
    """{'points': [[x, y, z]...], 'n': N, name: values...} for every point-data array."""
    piece = ET.parse(path).getroot().find("PolyData/Piece")
    out = {"n": int(piece.get("NumberOfPoints")),
           "points": _values(piece.find("Points/DataArray"))}
    for array in piece.find("PointData"):
        out[array.get("Name")] = _values(array)
    return out


def read_pvd(path):
    """[(t, absolute .vtp path)] in file order."""
    root = ET.parse(path).getroot()
    base = os.path.dirname(path)
    return [(float(d.get("timestep")), os.path.join(base, d.get("file")))
            for d in root.find("Collection")]
