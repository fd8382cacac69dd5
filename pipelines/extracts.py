# script-version: 2.0
# renders: no
"""Extracts written during the run: <insitu>/diagnostics.csv, one row per call with the
time, the front position, the entrained volume and the gauge thicknesses (the solver's
diagnostics, as published on the "diagnostics" channel), and particle extracts
<insitu>/particles_<step>.vtp every DEBRISFLOW_PARTICLE_EXTRACT_EVERY calls.
Both read the channels' data objects in place (df.local) and write them with plain VTK
and Python, no proxies: about a millisecond a call for the CSV."""
import os

from paraview import catalyst
from paraview.simple import TrivialProducer

import debrisflow_insitu as df

diagnostics = TrivialProducer(registrationName="diagnostics")
particles = TrivialProducer(registrationName="particles")
calls = 0
csv_file = None

options = catalyst.Options()


def catalyst_execute(info):
    global calls, csv_file
    df.begin(info)
    table = df.local(diagnostics, info.time)
    columns = range(table.GetNumberOfColumns())
    if csv_file is None:
        csv_file = open(os.path.join(df.output_dir(), "diagnostics.csv"), "w")
        csv_file.write(",".join(table.GetColumnName(c) for c in columns) + "\n")
    csv_file.write(",".join("%.10g" % table.GetColumn(c).GetValue(0) for c in columns) + "\n")
    csv_file.flush()
    if calls % df.particle_extract_every() == 0:
        from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
        writer = vtkXMLPolyDataWriter()
        writer.SetFileName(os.path.join(df.output_dir(), "particles_%06d.vtp" % info.timestep))
        writer.SetInputData(df.local(particles, info.time))
        writer.SetDataModeToAppended()
        writer.EncodeAppendedDataOff()
        writer.Write()
    calls += 1
