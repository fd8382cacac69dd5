# script-version: 2.0
# renders: no
"""Extracts written during the run: <insitu>/diagnostics.csv, one row per call with the
time, the front position, the entrained volume and the gauge thicknesses (the solver's
diagnostics, as published on the "diagnostics" channel), and particle extracts
<insitu>/particles_<step>.vtp every DEBRISFLOW_PARTICLE_EXTRACT_EVERY calls."""
import os

from paraview import catalyst, servermanager
from paraview.simple import SaveData, TrivialProducer

import debrisflow_insitu as df

diagnostics = TrivialProducer(registrationName="diagnostics")
particles = TrivialProducer(registrationName="particles")
calls = 0

options = catalyst.Options()


def catalyst_execute(info):
    global calls
    df.begin(info)
    table = servermanager.Fetch(diagnostics)
    names = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
    values = [table.GetColumn(c).GetValue(0) for c in range(table.GetNumberOfColumns())]
    path = os.path.join(df.output_dir(), "diagnostics.csv")
    header = not os.path.exists(path) or calls == 0
    with open(path, "w" if calls == 0 else "a") as out:
        if header:
            out.write(",".join(names) + "\n")
        out.write(",".join("%.10g" % v for v in values) + "\n")
    if calls % df.particle_extract_every() == 0:
        SaveData(os.path.join(df.output_dir(), "particles_%06d.vtp" % info.timestep), proxy=particles)
    calls += 1
