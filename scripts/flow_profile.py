"""Gray & Kokelaar's shear fraction beta of a run's flow, read from its particle files:
for each column of the flow (0.5 m along x, between the gate and the bend at 78 m) the
least-squares slope b of the speed along x against the bed-normal height, volume by
count (a lattice of dp), beta = b h / (2 U) with h the column's depth and U its mean
speed; printed as medians over the head's 2 m, the 4 m behind it, the 9 m behind those
and the rest. The beta `pore_pressure.segregation: profile` takes (docs/model.md), but
with the particles counted, not weighted by volume, and the speed along x.

    /usr/bin/python3 scripts/flow_profile.py RUN DP T1,T2,...
"""
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

COLUMN = 0.5


def read(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    o = r.GetOutput()
    pd = o.GetPointData()
    return (vtk_to_numpy(o.GetPoints().GetData()), vtk_to_numpy(pd.GetArray("velocity")),
            vtk_to_numpy(pd.GetArray("state")))


def particle_files(run):
    """(time, path) of each particle file a run's particles.pvd lists."""
    pvd_path = os.path.join(run, "particles.pvd")
    if not os.path.isfile(pvd_path):
        sys.exit(f"error: {pvd_path}: no such file (run with output.vtk: true)")
    pvd = ET.parse(pvd_path).getroot()
    return [(float(d.get("timestep")), os.path.join(run, d.get("file"))) for d in pvd.iter("DataSet")]


def main(run, dp, times):
    files = particle_files(run)
    for t in times:
        when, path = min(files, key=lambda f: abs(f[0] - t))
        x, v, state = read(path)
        flow = (state == 1) & (x[:, 0] > 0) & (x[:, 0] < 78)
        xs, zs, us = x[flow, 0], x[flow, 2], v[flow, 0]
        cols = np.floor(xs / COLUMN).astype(int)
        front = xs.max()
        rows = []
        for c in np.unique(cols):
            k = cols == c
            if k.sum() < 6:
                continue
            z, u = zs[k], us[k]
            h = k.sum() * dp * dp / COLUMN
            U = u.mean()
            b = np.cov(z, u, bias=True)[0, 1] / z.var()
            rows.append((c * COLUMN, h, U, b * h / (2 * U) if U > 0.1 else np.nan))
        rows = np.array(rows)
        print("t = %.2f s, front at %.1f m" % (when, front))
        for lo, hi in ((front - 2, front + 1), (front - 6, front - 2), (front - 15, front - 6), (0, front - 15)):
            k = (rows[:, 0] >= lo) & (rows[:, 0] < hi)
            if k.sum():
                print("  x %5.1f to %5.1f m: h %.3f m, U %.2f m/s, beta median %.3f (%.2f to %.2f), %d columns" % (
                    max(lo, 0), hi, np.nanmean(rows[k, 1]), np.nanmean(rows[k, 2]), np.nanmedian(rows[k, 3]),
                    np.nanmin(rows[k, 3]), np.nanmax(rows[k, 3]), k.sum()))


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]), [float(t) for t in sys.argv[3].split(",")])
