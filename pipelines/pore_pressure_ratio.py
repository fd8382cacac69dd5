# script-version: 2.0
# renders: yes
"""Particles coloured by the pore-pressure ratio lambda = p_pw / p_tot (0 to 1): a side
view of the channel's centre section and, in 3-D, a top view, framed on the flowing
material. Writes <insitu>/pore_pressure_side_<step>.png (and _top_ in 3-D)."""
from paraview import catalyst
from paraview.simple import CreateView, Show, TrivialProducer

import debrisflow_insitu as df

particles = TrivialProducer(registrationName="particles")
size = df.image_size()
views = {}
displays = {}
labels = {}
moving = df.flowing(particles)

options = catalyst.Options()


def _setup():
    sides = ["side"] if df.dimension() == 2 else ["side", "top"]
    for side in sides:
        view = CreateView("RenderView")
        df.white_background(view, size)
        source = df.section(particles) if side == "side" else particles
        display = Show(source, view)
        display.SetRepresentationType("Points")
        df.color_legend(display, view, "lambda", "pore-pressure ratio lambda (-)", "Blue Orange (divergent)", [0.0, 1.0])
        views[side], displays[side], labels[side] = view, display, df.time_label(view)


def catalyst_execute(info):
    df.begin(info)
    if not views:
        _setup()
    b = df.bounds_of(moving, info.time)
    if not df.valid(b):
        b = df.bounds_of(particles, info.time)
    for side, view in views.items():
        df.update_time(labels[side], info, view)
        df.frame(view, b, side)
        df.point_size(displays[side], view)
        df.save_image(view, "pore_pressure_" + side, info, size)
