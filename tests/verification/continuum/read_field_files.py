#!/usr/bin/python3
"""Reads continuum_wave's ParaView field files with VTK (Debian's python3-vtk9) and compares them with
the run's own probe series in continuum.h5 (h5py).

  read_field_files.py SERIES.pvd CONTINUUM.h5 EVERY AXIS [X Y]

The .pvd series is a list of (time, .pvtu) entries (parsed as XML: VTK has no reader of its own for it,
ParaView's is part of ParaView); each .pvtu is read with vtkXMLPUnstructuredGridReader, whose
Lagrange cells are evaluated at every probe plane with VTK's own shape functions (the cell's
EvaluatePosition; vtkProbeFilter's locator misses the 1-D mesh's cells) at x, y = X, Y on a 3-D mesh (on
the 1-D column, AXIS = x, the mesh's one coordinate is z). Frame k is the field at probe sample
k * EVERY (probes every step). The displacement, velocity and stress there must equal the probes'
plane averages (the column is laterally uniform: the field at any x, y is the plane average).

Tolerance: 1e-5 of the largest magnitude of each probe series. deal.II writes the fields as float32
(relative rounding 2^-24 = 6e-8) at equispaced points; VTK's Lagrange interpolation through them
reproduces the degree-p field, amplifying the rounding by its Lebesgue constant (< 3 for p <= 4), and the
float32 point coordinates move the probe by 6e-8 of its position; 1e-5 leaves two orders of margin over
these, while a frame one snapshot interval off, a wrong component or sign is off by O(1).
Prints one line per frame; exit status 1 on the first mismatch.
"""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

STRESS = ["stress_xx", "stress_yy", "stress_zz", "stress_yz", "stress_xz", "stress_xy"]


def evaluate(grid, x):
    """Every point array of `grid` at `x`: the Lagrange cell holding x, VTK's shape functions at x."""
    sub, dist2 = vtk.reference(0), vtk.reference(0.0)
    closest, pcoords = [0.0] * 3, [0.0] * 3
    for c in range(grid.GetNumberOfCells()):
        lo_hi = grid.GetCell(c).GetBounds()
        if not all(lo_hi[2 * a] - 1e-9 <= x[a] <= lo_hi[2 * a + 1] + 1e-9 for a in range(3)):
            continue
        cell = grid.GetCell(c)
        weights = [0.0] * cell.GetNumberOfPoints()
        if cell.EvaluatePosition(x, closest, sub, pcoords, dist2, weights) != 1:
            continue
        ids = [cell.GetPointId(i) for i in range(cell.GetNumberOfPoints())]
        data = grid.GetPointData()
        out = {}
        for a in range(data.GetNumberOfArrays()):
            values = vtk_to_numpy(data.GetArray(a)).astype(float)
            out[data.GetArrayName(a)] = np.tensordot(weights, values[ids], axes=1).reshape(-1)
        return out
    return None


def three(values, name):
    """A 3-component field: a vector in 3-D, three scalars on the 1-D mesh."""
    return values[name] if name in values else np.array([values[f"{name}_{c}"][0] for c in "xyz"])


def main():
    pvd, h5, every, axis = Path(sys.argv[1]), sys.argv[2], int(sys.argv[3]), sys.argv[4]
    xy = [float(v) for v in sys.argv[5:7]] if axis == "z" else None
    frames = [(float(d.get("timestep")), pvd.parent / d.get("file")) for d in ET.parse(pvd).getroot().iter("DataSet")]
    with h5py.File(h5, "r") as f:
        t = f["probes/time"][()]
        z = f["probes/layers/z"][()]
        probes = {"displacement": f["probes/layers/displacement"][()], "velocity": f["probes/layers/velocity"][()],
                  "stress": f["probes/layers/stress"][()]}
    scale = {k: np.abs(v).max() for k, v in probes.items()}
    if len(frames) != (len(t) - 1) // every + 1:
        sys.exit(f"{pvd}: {len(frames)} frames, expected {(len(t) - 1) // every + 1} for {len(t)} probe samples")
    for k, (time, pvtu) in enumerate(frames):
        n = k * every
        if abs(time - t[n]) > 1e-12 * abs(t[-1]):
            sys.exit(f"{pvtu}: time {time!r}, the probe sample {n} is at {t[n]!r}")
        reader = vtk.vtkXMLUnstructuredGridReader() if pvtu.suffix == ".vtu" else vtk.vtkXMLPUnstructuredGridReader()
        reader.SetFileName(str(pvtu))
        reader.Update()
        grid = reader.GetOutput()
        if grid.GetNumberOfCells() == 0:
            sys.exit(f"{pvtu}: no cells")
        read = {name: [] for name in probes}
        for zk in z:
            values = evaluate(grid, (zk, 0.0, 0.0) if axis == "x" else (xy[0], xy[1], zk))
            if values is None:
                sys.exit(f"{pvtu}: the probe plane z = {zk} lies outside the mesh")
            read["displacement"].append(three(values, "displacement"))
            read["velocity"].append(three(values, "velocity"))
            read["stress"].append([values[s][0] for s in STRESS])
        worst = {}
        for name, values in read.items():
            err = np.abs(np.array(values) - probes[name][n]).max() / scale[name]
            worst[name] = err
            if not err <= 1e-5:
                sys.exit(f"{pvtu}: {name} differs from probes/layers/{name}[{n}] by {err:.3e} of its largest value")
        print(f"frame {k} t = {time:.6e} s ({grid.GetNumberOfCells()} cells, type {grid.GetCellType(0)}): "
              + ", ".join(f"{n} {e:.1e}" for n, e in worst.items()))
    print(f"frames {len(frames)}")


if __name__ == "__main__":
    main()
