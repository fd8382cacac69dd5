"""Reads a run's particles.pvd with ParaView and checks what a user will see."""
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile, UpdatePipeline

run = sys.argv[1]
reader = OpenDataFile(run + "/particles.pvd")
times = list(reader.TimestepValues)
assert len(times) == 3, f"expected outputs at t = 0, 0.01, 0.02, got {times}"
assert abs(times[0]) < 1e-12 and abs(times[-1] - 0.02) < 1e-3, times
UpdatePipeline(time=times[-1], proxy=reader)
data = servermanager.Fetch(reader)
n = data.GetNumberOfPoints()
assert n > 1000, n
assert data.GetNumberOfVerts() == n, "one vertex cell per particle"
pd = data.GetPointData()
for name, comps in [("velocity", 3), ("density", 1), ("pressure", 1), ("material", 1), ("state", 1), ("id", 1)]:
    arr = pd.GetArray(name)
    assert arr is not None, f"missing array {name}"
    assert arr.GetNumberOfComponents() == comps, (name, arr.GetNumberOfComponents())
    assert arr.GetNumberOfTuples() == n, name
# a Newtonian run without a bed holds no rheology fields and no displacements (docs/insitu.md)
for name in ["displacement", "mu_eff", "lambda", "tau_y", "shear_rate"]:
    assert pd.GetArray(name) is None, f"array {name} in a Newtonian run without a bed"
rho = pd.GetArray("density").GetRange()
assert 990 < rho[0] and rho[1] < 1100, rho
# 2-D case: points lie in the x-z plane
bounds = data.GetBounds()
assert bounds[2] == bounds[3] == 0.0, bounds
print(f"read {n} particles at t = {times[-1]:.3f}; density {rho[0]:.1f}..{rho[1]:.1f}")
