# script-version: 2.0
# renders: yes
"""Particles coloured by phase (boundary, debris, static sediment, mobile sediment),
side view of the channel's centre section, framed on the flowing material.
Writes <insitu>/yielded_phase_<step>.png."""
from paraview import catalyst
from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, GetScalarBar, Show,
                             TrivialProducer)

import debrisflow_insitu as df

particles = TrivialProducer(registrationName="particles")
size = df.image_size()
view = CreateView("RenderView")
df.white_background(view, size)
display = None
label = df.time_label(view)
moving = df.flowing(particles)

options = catalyst.Options()


def _setup():
    global display
    display = Show(df.section(particles), view)
    display.SetRepresentationType("Points")
    ColorBy(display, ("POINTS", "state"))
    lut = GetColorTransferFunction("state")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = [str(v) for pair in df.STATES for v in pair]
    lut.IndexedColors = [0.62, 0.62, 0.62,   # boundary
                         0.80, 0.33, 0.10,   # debris
                         0.45, 0.32, 0.18,   # static sediment
                         0.98, 0.80, 0.15]   # mobile sediment
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "phase"
    bar.TitleColor = [0.1, 0.1, 0.1]
    bar.LabelColor = [0.1, 0.1, 0.1]
    bar.WindowLocation = "Upper Right Corner"


def catalyst_execute(info):
    df.begin(info)
    if display is None:
        _setup()
    df.update_time(label, info, view)
    b = df.bounds_of(moving, info.time)
    if not df.valid(b):
        b = df.bounds_of(particles, info.time)
    df.frame(view, b, "side")
    df.point_size(display, view)
    df.save_image(view, "yielded_phase", info, size)
