"""What a 2-D flume run's debris holds at a gauge, particle by particle, from its particle
files: for each output time, the flowing debris (state 1) within half the gauge window of
x, their count, the window's basal normal stress sigma (their bed-normal weight per metre
of bed, each particle rho_0 dp^2 per metre of width), the mean effective pressure sigma'
of all of them and of the lowest quarter, the ratio 1 - sigma'/sigma, and the means of
the solid fraction, the coarse fraction and the speed. It tells whether a gauge's
pore-pressure ratio is set by sigma' or by the thickness (docs/validation.md, "Why the
body's ratio is low").

    /usr/bin/python3 scripts/gauge_particles.py RUN X DP [RHO0 [G_NORMAL [WINDOW]]]

RHO0 (default 2076 kg/m^3) and G_NORMAL (8.4088 m/s^2, 9.81 cos 31) are the gate
release's; WINDOW (1 m) the gauges' width. Run the case with output.vtk: true.
"""
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from flow_profile import particle_files


def fields(path, names):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    o = r.GetOutput()
    pd = o.GetPointData()
    out = {"x": vtk_to_numpy(o.GetPoints().GetData())}
    for n in names:
        a = pd.GetArray(n)
        if a is None:
            sys.exit(f"error: {path}: no field {n} (a run of a debris with pore_pressure writes it)")
        out[n] = vtk_to_numpy(a)
    return out


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    run, xg, dp = argv[0], float(argv[1]), float(argv[2])
    rho0 = float(argv[3]) if len(argv) > 3 else 2076.0
    g_n = float(argv[4]) if len(argv) > 4 else 8.4088
    window = float(argv[5]) if len(argv) > 5 else 1.0
    if not (dp > 0 and rho0 > 0 and g_n > 0 and window > 0):
        sys.exit("error: DP, RHO0, G_NORMAL and WINDOW must be positive")
    names = ["state", "velocity", "effective_pressure", "solid_fraction", "coarse"]
    files = particle_files(run)
    print("   t (s)  n  sigma (Pa)  sigma' mean / lowest quarter (Pa)  1 - sigma'/sigma  m      chi   |v| (m/s)")
    for t, path in files:
        f = fields(path, names)
        sel = (np.abs(f["x"][:, 0] - xg) < 0.5 * window) & (f["state"] == 1)
        n = int(sel.sum())
        if n == 0:
            continue
        z = f["x"][sel, 2]  # 2-D runs write [x, 0, z]
        s = f["effective_pressure"][sel]
        low = s[np.argsort(z)[: max(1, n // 4)]]
        sigma = n * rho0 * dp * dp * g_n / window
        print(f"{t:8.2f} {n:3d} {sigma:10.0f}  {s.mean():8.0f} / {low.mean():5.0f}"
              f"                   {1 - s.mean() / sigma:6.2f}        {f['solid_fraction'][sel].mean():.3f}"
              f"  {f['coarse'][sel].mean():.2f}  {np.linalg.norm(f['velocity'][sel], axis=1).mean():6.2f}")


if __name__ == "__main__":
    main(sys.argv[1:])
